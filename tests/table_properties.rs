//! Bounded property tests of the table-file reader (`swingarm::table`): arbitrary bytes,
//! table-like text and mutations of a real table (lines cut, repeated, swapped, words
//! replaced, bytes flipped), each also resealed with a right checksum so that the checks
//! behind it are reached. The reader never panics, and every file it accepts passes every
//! check again ([`common::table_fuzz::fuzz_table`], the fuzz target).

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use common::table_fuzz::{body, fuzz_table, planar_text, sealed};
use proptest::prelude::*;
use swingarm::table::Table;
use swingarm_generated::Planar3R;

/// One change to the lines of a table.
#[derive(Clone, Debug)]
enum Mutation {
    Delete(usize),
    Repeat(usize),
    Swap(usize),
    Word(usize, usize, String),
    Flip(usize, u8),
    Cut(usize),
}

/// Words a table might hold: keywords, counts, numbers that are and are not admissible.
fn word() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("entry".to_owned()),
        Just("joint".to_owned()),
        Just("bins".to_owned()),
        Just("entries".to_owned()),
        Just("checksum".to_owned()),
        Just("NaN".to_owned()),
        Just("1e308".to_owned()),
        Just("-0".to_owned()),
        (-800i32..800).prop_map(|n| n.to_string()),
        (-20.0f64..20.0).prop_map(|x| format!("{x:?}")),
        "[0-9a-f]{1,17}",
    ]
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let at = 0usize..1000;
    prop_oneof![
        at.clone().prop_map(Mutation::Delete),
        at.clone().prop_map(Mutation::Repeat),
        at.clone().prop_map(Mutation::Swap),
        (at.clone(), 0usize..6, word()).prop_map(|(l, w, s)| Mutation::Word(l, w, s)),
        (0usize..60_000, any::<u8>()).prop_map(|(b, x)| Mutation::Flip(b, x)),
        (0usize..60_000).prop_map(Mutation::Cut),
    ]
}

/// `text` changed by `mutation`.
fn apply(text: &str, mutation: &Mutation) -> String {
    let mut lines: Vec<String> = text.split_inclusive('\n').map(str::to_owned).collect();
    let n = lines.len().max(1);
    match mutation {
        Mutation::Delete(k) if !lines.is_empty() => {
            lines.remove(k % n);
        }
        Mutation::Repeat(k) if !lines.is_empty() => {
            let line = lines[k % n].clone();
            lines.insert(k % n, line);
        }
        Mutation::Swap(k) if lines.len() > 1 => lines.swap(k % (n - 1), k % (n - 1) + 1),
        Mutation::Word(k, w, new) if !lines.is_empty() => {
            let mut words: Vec<String> =
                lines[k % n].split_whitespace().map(str::to_owned).collect();
            if !words.is_empty() {
                let at = w % words.len();
                words[at] = new.clone();
            }
            lines[k % n] = words.join(" ") + "\n";
        }
        Mutation::Flip(b, x) => {
            let mut bytes = lines.concat().into_bytes();
            if !bytes.is_empty() {
                let at = b % bytes.len();
                bytes[at] ^= x | 1;
            }
            return String::from_utf8_lossy(&bytes).into_owned();
        }
        Mutation::Cut(b) => {
            let all = lines.concat();
            let mut at = b % (all.len() + 1);
            while !all.is_char_boundary(at) {
                at -= 1;
            }
            return all[..at].to_owned();
        }
        _ => {}
    }
    lines.concat()
}

#[test]
fn the_real_table_is_accepted_and_passes_every_check() {
    // The target's own checks run on an accepted table, and accept this one.
    fuzz_table(planar_text().as_bytes());
    assert!(Table::<3>::read(planar_text(), &Planar3R).is_ok());
    assert!(Table::<3>::read(&sealed(&body(planar_text())), &Planar3R).is_ok());
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..600)) {
        fuzz_table(&bytes);
    }

    #[test]
    fn table_like_text_never_panics(
        header in prop::bool::ANY,
        lines in proptest::collection::vec(proptest::collection::vec(word(), 0..9), 0..12),
    ) {
        let mut text = if header {
            "swingarm-table 2\nrobot Planar3R\ndescription 0000000000000000\ndof 3\n".to_owned()
        } else {
            String::new()
        };
        for line in &lines {
            text += &(line.join(" ") + "\n");
        }
        fuzz_table(text.as_bytes());
        fuzz_table(sealed(&text).as_bytes());
    }

    #[test]
    fn mutated_tables_are_refused_or_pass_every_check(
        mutations in proptest::collection::vec(mutation(), 1..4),
    ) {
        let mut changed = planar_text().to_owned();
        for m in &mutations {
            changed = apply(&changed, m);
        }
        fuzz_table(changed.as_bytes());
        // Resealed, the checks behind the checksum speak.
        let mut resealed = body(planar_text());
        for m in &mutations {
            resealed = apply(&resealed, m);
        }
        fuzz_table(sealed(&resealed).as_bytes());
    }
}

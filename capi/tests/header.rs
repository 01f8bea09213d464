//! `include/swingarm.h` is written by hand; this test holds it to the Rust: every
//! `extern "C"` function of `src/ffi.rs` has a prototype with the same name, parameter
//! names and types (and no prototype lacks one), every `#[repr(C)]` struct of
//! `src/types.rs` a typedef with the same fields in the same order, and every constant of
//! `src/types.rs` and `src/error.rs` a `#define` with the same value.

#![allow(clippy::panic, reason = "a test fails by panicking")]

use std::collections::BTreeMap;
use std::path::Path;

fn read(path: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(path);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn rust(path: &str) -> syn::File {
    syn::parse_file(&read(path)).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// `SwingarmEvent` → `swingarm_event`.
fn snake(name: &str) -> String {
    let mut out = String::new();
    for (k, c) in name.chars().enumerate() {
        if c.is_ascii_uppercase() {
            if k > 0 {
                out.push('_');
            }
            out.push(c.to_ascii_lowercase());
        } else {
            out.push(c);
        }
    }
    out
}

/// A Rust type as the C tokens it is declared with, joined by single spaces.
fn c_type(ty: &syn::Type) -> String {
    match ty {
        syn::Type::Ptr(p) => {
            let inner = c_type(&p.elem);
            if p.const_token.is_some() {
                format!("const {inner} *")
            } else {
                format!("{inner} *")
            }
        }
        syn::Type::Path(p) => {
            let name = p
                .path
                .segments
                .last()
                .map(|s| s.ident.to_string())
                .unwrap_or_default();
            match name.as_str() {
                "i32" => "int32_t".to_string(),
                "u32" => "uint32_t".to_string(),
                "f64" => "double".to_string(),
                "usize" => "size_t".to_string(),
                "c_char" => "char".to_string(),
                other => snake(other),
            }
        }
        syn::Type::Tuple(t) if t.elems.is_empty() => "void".to_string(),
        other => panic!("no C type for {}", quote_type(other)),
    }
}

fn quote_type(ty: &syn::Type) -> String {
    format!("{ty:?}")
}

/// C text without comments, whitespace collapsed, `*` a word of its own.
fn words(text: &str) -> String {
    let mut out = String::new();
    let mut rest = text;
    while let Some(start) = rest.find("/*") {
        out.push_str(&rest[..start]);
        rest = rest[start..]
            .find("*/")
            .map_or("", |end| &rest[start + end + 2..]);
    }
    out.push_str(rest);
    let out = out.replace('*', " * ");
    out.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// A C declaration `type name` (or `type name[LEN]`) split into its type and name.
fn declared(text: &str) -> (String, String) {
    let text = text.trim();
    let (text, array) = match text.find('[') {
        Some(at) => (&text[..at], text[at..].trim().to_string()),
        None => (text, String::new()),
    };
    let parts: Vec<&str> = text.split(' ').filter(|w| !w.is_empty()).collect();
    let (name, ty) = parts
        .split_last()
        .unwrap_or_else(|| panic!("empty declaration"));
    (format!("{}{array}", ty.join(" ")), name.to_string())
}

/// The header's prototypes: name → (return type, [(type, name)]).
fn prototypes(header: &str) -> BTreeMap<String, (String, Vec<(String, String)>)> {
    let mut out = BTreeMap::new();
    for statement in words(header).split(';') {
        let statement = statement.trim();
        let statement = statement.rsplit('}').next().unwrap_or(statement).trim();
        if statement.contains("typedef") || !statement.ends_with(')') {
            continue;
        }
        let Some(open) = statement.find('(') else {
            continue;
        };
        let head = statement[..open].rsplit('#').next().unwrap_or_default();
        // A preprocessor line ends before the declaration: keep what follows the last
        // `#define … value` by taking the words after the last number or `extern "C" {`.
        let head = head.rsplit(['{']).next().unwrap_or(head);
        let (ret, name) = declared(last_declaration(head));
        let params = statement[open + 1..statement.len() - 1]
            .split(',')
            .map(declared)
            .collect();
        out.insert(name, (ret, params));
    }
    out
}

/// The declaration at the end of `head`, after any `#define NAME VALUE` lines that
/// collapsing whitespace joined to it.
fn last_declaration(head: &str) -> &str {
    let words: Vec<&str> = head.split(' ').collect();
    let start = words
        .iter()
        .rposition(|w| w.parse::<f64>().is_ok() || *w == "\"C\"")
        .map_or(0, |k| k + 1);
    let skip: usize = words[..start].iter().map(|w| w.len() + 1).sum();
    &head[skip.min(head.len())..]
}

#[test]
fn every_function_has_its_prototype() {
    let header = read("include/swingarm.h");
    let declared = prototypes(&header);
    let ffi = rust("src/ffi.rs");
    let mut exported = BTreeMap::new();
    for item in &ffi.items {
        let syn::Item::Fn(f) = item else { continue };
        if f.sig.abi.is_none() {
            continue;
        }
        let name = f.sig.ident.to_string();
        let ret = match &f.sig.output {
            syn::ReturnType::Default => "void".to_string(),
            syn::ReturnType::Type(_, ty) => c_type(ty),
        };
        let params: Vec<(String, String)> = (f.sig.inputs.iter())
            .map(|input| match input {
                syn::FnArg::Typed(p) => {
                    let syn::Pat::Ident(id) = &*p.pat else {
                        panic!("{name}: a pattern")
                    };
                    (c_type(&p.ty), id.ident.to_string())
                }
                syn::FnArg::Receiver(_) => panic!("{name}: a receiver"),
            })
            .collect();
        exported.insert(name, (ret, params));
    }
    assert_eq!(
        exported.len(),
        17,
        "the exported functions: {:?}",
        exported.keys()
    );
    for (name, signature) in &exported {
        match declared.get(name) {
            Some(found) => assert_eq!(found, signature, "{name}: header against Rust"),
            None => panic!("{name} has no prototype in include/swingarm.h"),
        }
    }
    for name in declared.keys() {
        assert!(
            exported.contains_key(name),
            "{name} is declared but not exported"
        );
    }
}

#[test]
fn every_struct_has_its_typedef() {
    let header = words(&read("include/swingarm.h"));
    let types = rust("src/types.rs");
    let mut count = 0;
    for item in &types.items {
        let syn::Item::Struct(s) = item else { continue };
        let c_name = snake(&s.ident.to_string());
        let open = format!("typedef struct {c_name} {{");
        let Some(at) = header.find(&open) else {
            panic!("no typedef of {c_name}");
        };
        let body = &header[at + open.len()..];
        let body = &body[..body.find('}').unwrap_or(body.len())];
        let fields: Vec<(String, String)> = body
            .split(';')
            .filter(|f| !f.trim().is_empty())
            .map(declared)
            .map(|(ty, name)| {
                // `double q[SWINGARM_MAX_JOINTS]` is split as type `double`, name `q`, and
                // the length moved to the type.
                match name.find('[') {
                    Some(k) => (format!("{ty}{}", &name[k..]), name[..k].to_string()),
                    None => (ty, name),
                }
            })
            .collect();
        let rust_fields: Vec<(String, String)> = s
            .fields
            .iter()
            .map(|f| {
                let name = f.ident.as_ref().map(|i| i.to_string()).unwrap_or_default();
                let ty = match &f.ty {
                    syn::Type::Array(a) => {
                        let len = match &a.len {
                            syn::Expr::Path(p) => p
                                .path
                                .segments
                                .last()
                                .map(|s| format!("SWINGARM_{}", s.ident))
                                .unwrap_or_default(),
                            _ => panic!("{c_name}.{name}: a length that is not a constant"),
                        };
                        format!("{}[{len}]", c_type(&a.elem))
                    }
                    other => c_type(other),
                };
                (ty, name)
            })
            .collect();
        let fields: Vec<(String, String)> = fields
            .into_iter()
            .map(|(ty, name)| (ty.replace(" [", "["), name))
            .collect();
        assert_eq!(fields, rust_fields, "{c_name}: header against Rust");
        count += 1;
    }
    assert_eq!(count, 4, "the interface's structs");
}

#[test]
fn every_constant_has_its_define() {
    let header = read("include/swingarm.h");
    let defines: BTreeMap<String, String> = header
        .lines()
        .filter_map(|l| l.trim().strip_prefix("#define "))
        .filter_map(|l| {
            let mut words = l.split_whitespace();
            Some((words.next()?.to_string(), words.next()?.to_string()))
        })
        .collect();
    let mut count = 0;
    for file in ["src/types.rs", "src/error.rs"] {
        for item in &rust(file).items {
            let syn::Item::Const(c) = item else { continue };
            let syn::Expr::Lit(lit) = &*c.expr else {
                continue;
            };
            let syn::Lit::Int(value) = &lit.lit else {
                continue;
            };
            let name = format!("SWINGARM_{}", c.ident);
            assert_eq!(
                defines.get(&name).map(String::as_str),
                Some(value.base10_digits()),
                "{name} in {file}"
            );
            count += 1;
        }
    }
    assert_eq!(count, 31, "the constants");
    for name in defines.keys().filter(|n| n.as_str() != "SWINGARM_CAPI_H") {
        let bare = name.trim_start_matches("SWINGARM_");
        let known = ["src/types.rs", "src/error.rs"]
            .iter()
            .any(|f| read(f).contains(&format!("pub const {bare}:")));
        assert!(known, "{name} is defined in the header but not in the Rust");
    }
}

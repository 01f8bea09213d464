//! A cubic raster of frame 0, one bit per voxel: set where the region holds the voxel's
//! centre. Centres sit on the lattice `h·ℤ³`, so the raster at `h/2` holds every centre
//! of the raster at `h`.

/// A raster of one region of frame 0's space, one bit per cubic voxel of side `cell`,
/// set where the region holds the voxel's centre. Voxel `(x, y, z)` (each from 0) has its
/// centre at `(x − half, y − half, z − half_z)·cell`: the centres are the lattice points
/// within `half` cells of the base, and `half_z = 0` for a section (one layer, `z = 0`).
#[derive(Clone, Debug, PartialEq)]
pub struct Voxels {
    /// The side of a voxel (m).
    pub cell: f64,
    /// Voxels along x and along y: `2·half + 1`.
    pub width: usize,
    /// Layers along z: `2·half + 1`, or 1 for a section of the plane `z = 0`.
    pub layers: usize,
    half: usize,
    bits: Vec<u64>,
}

/// A voxel's coordinates, each from 0.
pub type Cell = [usize; 3];

impl Voxels {
    /// An empty raster of centres within `half` cells of the base along each axis; a
    /// `section` holds only the layer `z = 0`.
    pub(crate) fn empty(cell: f64, half: usize, section: bool) -> Voxels {
        let width = 2 * half + 1;
        let layers = if section { 1 } else { width };
        Voxels {
            cell,
            width,
            layers,
            half,
            bits: vec![0; (width * width * layers).div_ceil(64)],
        }
    }

    /// Lattice steps from the base to the raster's edge along x and y (and z, unless a
    /// section): `width = 2·half + 1`.
    pub fn half(&self) -> usize {
        self.half
    }

    /// The raster as run lengths, voxel index ascending: voxels not set, then set, then
    /// not set, …, summing to [`Voxels::len`] (the first run may be 0). Compact for
    /// regions, which are blobs.
    pub fn runs(&self) -> Vec<usize> {
        let mut runs = Vec::new();
        let (mut state, mut length) = (false, 0);
        for k in 0..self.len() {
            if self.holds(k) != state {
                runs.push(length);
                (state, length) = (!state, 0);
            }
            length += 1;
        }
        runs.push(length);
        runs
    }

    /// The raster of side `cell` about the base, `half` steps each way (one layer when
    /// `section`), from its [`Voxels::runs`]; `None` when they do not sum to its voxels
    /// or the raster would have more than [`MAX_VOXELS`](super::MAX_VOXELS).
    pub fn from_runs(cell: f64, half: usize, section: bool, runs: &[usize]) -> Option<Voxels> {
        let width = half.checked_mul(2)?.checked_add(1)?;
        let layers = if section { 1 } else { width };
        let len = width.checked_mul(width)?.checked_mul(layers)?;
        if len > super::MAX_VOXELS || !(cell.is_finite() && cell > 0.0) {
            return None;
        }
        let mut out = Voxels::empty(cell, half, section);
        let mut at = 0usize;
        for (n, &run) in runs.iter().enumerate() {
            let end = at.checked_add(run).filter(|&e| e <= len)?;
            if n % 2 == 1 {
                (at..end).for_each(|k| out.set(k));
            }
            at = end;
        }
        (at == len).then_some(out)
    }

    /// Whether this is a section of the plane `z = 0` (one layer) rather than a volume.
    pub fn is_section(&self) -> bool {
        self.layers == 1
    }

    /// The number of voxels.
    pub fn len(&self) -> usize {
        self.width * self.width * self.layers
    }

    /// Whether the raster has no voxels at all (never: it has at least one).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    pub(crate) fn index(&self, [x, y, z]: Cell) -> usize {
        (z * self.width + y) * self.width + x
    }

    pub(crate) fn cell_of(&self, index: usize) -> Cell {
        let x = index % self.width;
        let y = index / self.width % self.width;
        [x, y, index / (self.width * self.width)]
    }

    /// The centre of a voxel: `(x, y, z)` in frame 0 (m).
    pub fn centre(&self, [x, y, z]: Cell) -> [f64; 3] {
        let half_z = if self.is_section() { 0 } else { self.half };
        let at = |k: usize, half: usize| (k as f64 - half as f64) * self.cell;
        [at(x, self.half), at(y, self.half), at(z, half_z)]
    }

    /// The voxel whose centre is nearest `p` (frame 0, m), if it is in the raster.
    pub fn nearest(&self, p: [f64; 3]) -> Option<Cell> {
        let half_z = if self.is_section() { 0 } else { self.half };
        let along = |v: f64, half: usize, n: usize| {
            let k = (v / self.cell).round() + half as f64;
            (k.is_finite() && k >= 0.0 && k < n as f64).then_some(k as usize)
        };
        Some([
            along(p[0], self.half, self.width)?,
            along(p[1], self.half, self.width)?,
            along(p[2], half_z, self.layers)?,
        ])
    }

    /// Whether the region holds voxel `cell`'s centre; `false` outside the raster.
    pub fn contains(&self, [x, y, z]: Cell) -> bool {
        if x >= self.width || y >= self.width || z >= self.layers {
            return false;
        }
        self.holds(self.index([x, y, z]))
    }

    pub(crate) fn holds(&self, index: usize) -> bool {
        self.bits[index / 64] >> (index % 64) & 1 == 1
    }

    pub(crate) fn set(&mut self, index: usize) {
        self.bits[index / 64] |= 1 << (index % 64);
    }

    pub(crate) fn clear(&mut self, index: usize) {
        self.bits[index / 64] &= !(1 << (index % 64));
    }

    /// The same voxels, none set.
    pub(crate) fn cleared(&self) -> Voxels {
        Voxels {
            cell: self.cell,
            width: self.width,
            layers: self.layers,
            half: self.half,
            bits: vec![0; self.bits.len()],
        }
    }

    /// The number of voxels set.
    pub fn count(&self) -> usize {
        self.bits.iter().map(|w| w.count_ones() as usize).sum()
    }

    /// The region's measure: its volume (m³), or its area (m²) for a section.
    pub fn measure(&self) -> f64 {
        self.count() as f64 * self.unit()
    }

    /// The voxels on the region's boundary: set with a face neighbour not set, or not
    /// set with a face neighbour set. Their measure is the resolution's error of
    /// [`Voxels::measure`]: a centre count errs only in voxels the boundary crosses.
    pub fn boundary(&self) -> usize {
        (0..self.len())
            .filter(|&k| {
                let here = self.holds(k);
                let edge = self.neighbours(k).count() < if self.is_section() { 4 } else { 6 };
                (here && edge) || self.neighbours(k).any(|n| self.holds(n) != here)
            })
            .count()
    }

    /// The measure of one voxel: `h³`, or `h²` for a section.
    pub fn unit(&self) -> f64 {
        if self.is_section() {
            self.cell * self.cell
        } else {
            self.cell * self.cell * self.cell
        }
    }

    /// Every voxel set, as indices, ascending.
    pub(crate) fn members(&self) -> impl Iterator<Item = usize> + '_ {
        (0..self.len()).filter(|&k| self.holds(k))
    }

    /// The voxels set, as cells, ascending.
    pub fn cells(&self) -> impl Iterator<Item = Cell> + '_ {
        self.members().map(|k| self.cell_of(k))
    }

    /// The face neighbours of a voxel within the raster (4 in a section, else up to 6).
    pub(crate) fn neighbours(&self, index: usize) -> impl Iterator<Item = usize> + '_ {
        let [x, y, z] = self.cell_of(index);
        let steps: [(usize, isize); 6] = [(0, -1), (0, 1), (1, -1), (1, 1), (2, -1), (2, 1)];
        steps.into_iter().filter_map(move |(axis, step)| {
            let mut c = [x, y, z];
            let n = [self.width, self.width, self.layers][axis];
            c[axis] = c[axis].checked_add_signed(step).filter(|&v| v < n)?;
            Some(self.index(c))
        })
    }

    pub(crate) fn same_cells(&self, other: &Voxels) -> bool {
        self.cell == other.cell
            && self.width == other.width
            && self.layers == other.layers
            && self.half == other.half
    }

    /// Keeps only the voxels `other` holds too (rasters of the same voxels; else empties).
    pub(crate) fn intersect(&mut self, other: &Voxels) {
        if !self.same_cells(other) {
            self.bits.fill(0);
            return;
        }
        for (a, b) in self.bits.iter_mut().zip(&other.bits) {
            *a &= b;
        }
    }

    /// Adds the voxels `other` holds (rasters of the same voxels; else nothing).
    pub(crate) fn unite(&mut self, other: &Voxels) {
        if self.same_cells(other) {
            for (a, b) in self.bits.iter_mut().zip(&other.bits) {
                *a |= b;
            }
        }
    }

    /// The number of voxels set here but not in `other`, or `None` when the two rasters
    /// do not cover the same voxels.
    pub fn outside(&self, other: &Voxels) -> Option<usize> {
        self.same_cells(other).then(|| {
            self.bits
                .iter()
                .zip(&other.bits)
                .map(|(a, b)| (a & !b).count_ones() as usize)
                .sum()
        })
    }

    /// The clearance of every voxel: the squared distance (in voxels², exact) from its
    /// centre to the nearest lattice centre not set, every centre beyond the raster
    /// counting as not set; 0 where the voxel is not set. Every centre strictly nearer
    /// than `√clearance · h` is set. The separable transform of Felzenszwalb and
    /// Huttenlocher (2012), one pass per axis: along x the distance to the nearest centre
    /// not set in the row (two scans), then the lower envelope of parabolas along y and
    /// (unless a section) z, skipping lines with no voxel set, which stay 0.
    /// Written into `out`, whose buffer is reused (a raster's worth of `f64`, 20 MB at
    /// 2 cm on the K-1207i).
    pub(crate) fn clearances(&self, out: &mut Vec<f64>) {
        let w = self.width;
        out.clear();
        out.resize(self.len(), 0.0);
        for (row, values) in out.chunks_exact_mut(w).enumerate() {
            self.row_distances(row * w, values);
        }
        let mut envelope = Envelope::default();
        let planes = w * w;
        // Along y: in each layer, one line per x; then along z, one line per (x, y).
        let ys = (0..self.layers).flat_map(|z| (z * planes..).take(w));
        envelope.lines(out, ys, w, w);
        if !self.is_section() {
            envelope.lines(out, 0..planes, planes, self.layers);
        }
    }

    /// The squared distance along x from each voxel of the row starting at `start` to the
    /// nearest centre not set in the row (or beyond its ends), into `values`.
    fn row_distances(&self, start: usize, values: &mut [f64]) {
        let mut run = 0usize; // steps since the last centre not set
        for (t, value) in values.iter_mut().enumerate() {
            run = if self.holds(start + t) { run + 1 } else { 0 };
            *value = run as f64;
        }
        let mut run = 0usize;
        for (t, value) in values.iter_mut().enumerate().rev() {
            run = if self.holds(start + t) { run + 1 } else { 0 };
            let d = value.min(run as f64);
            *value = d * d;
        }
    }

    /// The erosion by `radius` (m): a voxel stays only when every centre of the lattice
    /// within `radius` of its own is set (centres beyond the raster count as not set).
    pub(crate) fn eroded(&self, radius: f64) -> Voxels {
        let reach = (radius / self.cell).floor() as isize;
        let r2 = (radius / self.cell) * (radius / self.cell);
        let flat = self.is_section();
        let mut offsets = Vec::new();
        for dz in if flat { 0..=0 } else { -reach..=reach } {
            for dy in -reach..=reach {
                for dx in -reach..=reach {
                    let d2 = (dx * dx + dy * dy + dz * dz) as f64;
                    if d2 > 0.0 && d2 <= r2 + 1e-9 {
                        offsets.push([dx, dy, dz]);
                    }
                }
            }
        }
        let mut out = Voxels::empty(self.cell, self.half, flat);
        let n = [self.width, self.width, self.layers];
        for k in self.members() {
            let c = self.cell_of(k);
            let kept = offsets.iter().all(|o| {
                let moved: Option<Vec<usize>> = (0..3)
                    .map(|a| c[a].checked_add_signed(o[a]).filter(|&v| v < n[a]))
                    .collect();
                moved.is_some_and(|m| self.contains([m[0], m[1], m[2]]))
            });
            if kept {
                out.set(k);
            }
        }
        out
    }
}

/// The lower envelope of parabolas of one line of the distance transform, its buffers
/// kept between lines.
#[derive(Default)]
struct Envelope {
    /// The parabolas' apexes, in order.
    apex: Vec<usize>,
    /// Where each parabola starts being the lowest.
    from: Vec<f64>,
    /// The line before the transform.
    values: Vec<f64>,
    /// The line being transformed, with a centre not set beyond each end.
    line: Vec<f64>,
}

impl Envelope {
    /// Transforms the lines of `n` values `stride` apart in `out` starting at `starts`; a
    /// line with no voxel set stays 0.
    fn lines(
        &mut self,
        out: &mut [f64],
        starts: impl Iterator<Item = usize>,
        stride: usize,
        n: usize,
    ) {
        let mut line = core::mem::take(&mut self.line);
        for start in starts {
            line.clear();
            line.push(0.0); // beyond the raster
            line.extend((0..n).map(|t| out[start + t * stride]));
            line.push(0.0);
            if line.iter().all(|&v| v == 0.0) {
                continue;
            }
            self.transform(&mut line);
            for (t, &value) in line[1..=n].iter().enumerate() {
                out[start + t * stride] = value;
            }
        }
        self.line = line;
    }

    /// `f[q] ← min_p f[p] + (q − p)²`, in place.
    fn transform(&mut self, f: &mut [f64]) {
        let n = f.len();
        self.apex.clear();
        self.from.clear();
        self.apex.push(0);
        self.from.push(f64::NEG_INFINITY);
        let meet = |f: &[f64], p: usize, q: usize| {
            let (p2, q2) = ((p * p) as f64, (q * q) as f64);
            ((f[q] + q2) - (f[p] + p2)) / (2.0 * (q as f64 - p as f64))
        };
        for q in 1..n {
            let mut s = meet(f, self.apex[self.apex.len() - 1], q);
            while self.apex.len() > 1 && s <= self.from[self.from.len() - 1] {
                self.apex.pop();
                self.from.pop();
                s = meet(f, self.apex[self.apex.len() - 1], q);
            }
            self.apex.push(q);
            self.from.push(s);
        }
        self.values.clear();
        self.values.extend_from_slice(f);
        let values = &self.values;
        let mut k = 0;
        for (q, out) in f.iter_mut().enumerate() {
            while k + 1 < self.apex.len() && self.from[k + 1] < q as f64 {
                k += 1;
            }
            let p = self.apex[k];
            let d = q as f64 - p as f64;
            *out = values[p] + d * d;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn centres_sit_on_the_lattice_and_erosion_peels_a_ball() {
        let mut v = Voxels::empty(0.5, 4, false);
        assert_eq!(v.centre([4, 4, 4]), [0.0, 0.0, 0.0]);
        assert_eq!(v.nearest([0.26, -0.24, 2.0]), Some([5, 4, 8]));
        assert_eq!(v.nearest([0.0, 0.0, 2.3]), None);
        // A ball of radius 1.5 m: centres of norm ≤ 1.5.
        for k in 0..v.len() {
            let p = v.centre(v.cell_of(k));
            if p.iter().map(|x| x * x).sum::<f64>() <= 2.25 {
                v.set(k);
            }
        }
        assert_eq!(v.count(), 123);
        let e = v.eroded(0.5);
        // What stays has every face neighbour set: the ball of norm ≤ 1 (and a few more).
        assert!(e.count() < v.count() && e.contains([4, 4, 4]) && !e.contains([7, 4, 4]));
        assert_eq!(e.outside(&v), Some(0));
        let mut s = Voxels::empty(0.5, 4, true);
        assert_eq!(s.len(), 81);
        s.set(s.index([4, 4, 0]));
        assert_eq!(s.neighbours(s.index([4, 4, 0])).count(), 4);
        assert_eq!(s.measure(), 0.25);
        // In a section, one voxel set alone: its face neighbours are not set.
        let mut lone = Vec::new();
        s.clearances(&mut lone);
        assert_eq!(lone[s.index([4, 4, 0])], 1.0);
        assert_eq!(lone.iter().filter(|&&d| d != 0.0).count(), 1);
        // The clearance: the squared distance to the nearest centre not set, or beyond.
        let mut clearance = Vec::new();
        v.clearances(&mut clearance);
        let brute = |k: usize| -> f64 {
            if !v.holds(k) {
                return 0.0;
            }
            let c = v.cell_of(k).map(|c| c as isize);
            let mut best = f64::INFINITY;
            for z in -1..=9isize {
                for y in -1..=9isize {
                    for x in -1..=9isize {
                        let n = [x, y, z];
                        let out = n.iter().any(|&a| !(0..9).contains(&a));
                        if out || !v.contains(n.map(|a| a as usize)) {
                            let d = (0..3).map(|a| ((n[a] - c[a]) as f64).powi(2)).sum();
                            best = f64::min(best, d);
                        }
                    }
                }
            }
            best
        };
        assert!((0..v.len()).all(|k| clearance[k] == brute(k)));
        // The ball of norm ≤ 3 voxels: (2, 2, 1) cells away (norm 3) is in, (3, 1, 0) not.
        assert_eq!(clearance[v.index([4, 4, 4])], 10.0);
        let runs = v.runs();
        assert_eq!(runs.iter().sum::<usize>(), v.len());
        assert_eq!(Voxels::from_runs(0.5, 4, false, &runs), Some(v.clone()));
        assert_eq!(Voxels::from_runs(0.5, 4, false, &runs[1..]), None);
        assert_eq!(Voxels::from_runs(0.5, 4, true, &s.runs()), Some(s));
    }
}

//! A square raster of the arm's plane, one bit per cell: set where the region holds the
//! cell's centre.

/// A raster of one region of the plane of frame 0 (the plane the arm moves in), one bit
/// per square cell, set where the region holds the cell's centre. Cell `(col, row)` spans
/// `x ∈ origin[0] + [col, col + 1]·cell`, `y ∈ origin[1] + [row, row + 1]·cell`: row 0 is
/// the lowest, column 0 the leftmost.
#[derive(Clone, Debug, PartialEq)]
pub struct Grid {
    /// The lower-left corner of cell `(0, 0)`: `(x, y)` in frame 0 (m).
    pub origin: [f64; 2],
    /// The side of a cell (m).
    pub cell: f64,
    /// Cells along x.
    pub width: usize,
    /// Cells along y.
    pub height: usize,
    /// Bit `row · width + col`, 64 to a word.
    bits: Vec<u64>,
}

/// Slack of the inside test of a triangle, in squared cells: a cell centre on an edge
/// shared by two triangles belongs to both.
const EDGE_SLACK: f64 = 1e-9;

impl Grid {
    /// An empty grid of `width × height` cells of side `cell` from `origin`.
    pub(crate) fn empty(origin: [f64; 2], cell: f64, width: usize, height: usize) -> Grid {
        Grid {
            origin,
            cell,
            width,
            height,
            bits: vec![0; (width * height).div_ceil(64)],
        }
    }

    /// Whether the region holds the centre of cell `(col, row)`; `false` outside the grid.
    pub fn contains(&self, col: usize, row: usize) -> bool {
        if col >= self.width || row >= self.height {
            return false;
        }
        let index = row * self.width + col;
        self.bits[index / 64] >> (index % 64) & 1 == 1
    }

    /// The centre of cell `(col, row)`: `(x, y)` in frame 0 (m).
    pub fn centre(&self, col: usize, row: usize) -> [f64; 2] {
        [
            self.origin[0] + (col as f64 + 0.5) * self.cell,
            self.origin[1] + (row as f64 + 0.5) * self.cell,
        ]
    }

    /// The number of cells set.
    pub fn count(&self) -> usize {
        self.bits.iter().map(|w| w.count_ones() as usize).sum()
    }

    /// The region's area: the cells set times the area of one (m²).
    pub fn area(&self) -> f64 {
        self.count() as f64 * self.cell * self.cell
    }

    /// The number of cells set here but not in `other`, or `None` when the two grids
    /// do not cover the same cells.
    pub fn outside(&self, other: &Grid) -> Option<usize> {
        self.same_cells(other).then(|| {
            self.bits
                .iter()
                .zip(&other.bits)
                .map(|(a, b)| (a & !b).count_ones() as usize)
                .sum()
        })
    }

    fn same_cells(&self, other: &Grid) -> bool {
        self.origin == other.origin
            && self.cell == other.cell
            && self.width == other.width
            && self.height == other.height
    }

    fn set(&mut self, col: usize, row: usize) {
        let index = row * self.width + col;
        self.bits[index / 64] |= 1 << (index % 64);
    }

    /// Keeps only the cells `other` holds too (grids of the same cells; else empties).
    pub(crate) fn intersect(&mut self, other: &Grid) {
        if !self.same_cells(other) {
            self.bits.fill(0);
            return;
        }
        for (a, b) in self.bits.iter_mut().zip(&other.bits) {
            *a &= b;
        }
    }

    /// Sets every cell whose centre satisfies `inside`.
    pub(crate) fn fill(&mut self, inside: impl Fn([f64; 2]) -> bool) {
        for row in 0..self.height {
            for col in 0..self.width {
                if inside(self.centre(col, row)) {
                    self.set(col, row);
                }
            }
        }
    }

    /// Sets every cell whose centre lies in the triangle `abc` (points in frame 0, m),
    /// edges included; a degenerate triangle sets nothing.
    pub(crate) fn fill_triangle(&mut self, a: [f64; 2], b: [f64; 2], c: [f64; 2]) {
        // Grid units: cell centres at whole numbers.
        let unit = |p: [f64; 2]| {
            [
                (p[0] - self.origin[0]) / self.cell - 0.5,
                (p[1] - self.origin[1]) / self.cell - 0.5,
            ]
        };
        let (a, mut b, mut c) = (unit(a), unit(b), unit(c));
        let cross = |o: [f64; 2], p: [f64; 2], q: [f64; 2]| {
            (p[0] - o[0]) * (q[1] - o[1]) - (p[1] - o[1]) * (q[0] - o[0])
        };
        let twice_area = cross(a, b, c);
        if !twice_area.is_normal() {
            return; // zero (or not finite): covers no area
        }
        if twice_area < 0.0 {
            core::mem::swap(&mut b, &mut c);
        }
        // The whole numbers in the triangle's extent along axis `k` that index cells
        // (`as` saturates, and truncates towards zero what is not negative: a floor).
        let span = |k: usize, limit: usize| {
            let low = a[k].min(b[k]).min(c[k]).max(0.0);
            let high = a[k].max(b[k]).max(c[k]);
            let first = low as usize + usize::from((low as usize as f64) < low);
            let last = (high.max(0.0) as usize).min(limit - 1);
            (high >= 0.0 && first <= last).then_some((first, last))
        };
        let (Some((col_low, col_high)), Some((row_low, row_high))) =
            (span(0, self.width), span(1, self.height))
        else {
            return;
        };
        for row in row_low..=row_high {
            for col in col_low..=col_high {
                let p = [col as f64, row as f64];
                if cross(a, b, p) >= -EDGE_SLACK
                    && cross(b, c, p) >= -EDGE_SLACK
                    && cross(c, a, p) >= -EDGE_SLACK
                {
                    self.set(col, row);
                }
            }
        }
    }
}

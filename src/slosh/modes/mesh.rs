//! The liquid region of a convex section below a level free surface as a mapped structured
//! grid: columns at y = Y(ξ), each from the lower wall z_low(y) to the top
//! z_top(y) = min(free surface, upper wall), with z = z_low + s (z_top - z_low). The map is
//! evaluated exactly (wall intersections of the true segments) at every quadrature point, so
//! the only geometric approximation is the quadrature itself.
#![forbid(unsafe_code)]

use crate::geometry::{Section, Segment};

/// Relative tolerance (of the section width / height) below which a side piece is dropped
/// and an end column counts as degenerate (a point).
const THIN: f64 = 1e-6;

/// Wall crossings of the vertical line at `y`: (z_low, dz_low/dy, z_high, dz_high/dy);
/// `None` if the line misses the section.
pub(super) fn wall_column(section: &Section, y: f64) -> Option<(f64, f64, f64, f64)> {
    let scale = section.width().max(section.height());
    let eps = 1e-12 * scale;
    let mut lo = (f64::INFINITY, 0.0);
    let mut hi = (f64::NEG_INFINITY, 0.0);
    let mut take = |z: f64, slope: f64| {
        if z < lo.0 {
            lo = (z, slope);
        }
        if z > hi.0 {
            hi = (z, slope);
        }
    };
    for seg in section.segments() {
        match *seg {
            Segment::Line { start, end } => {
                let dy = end.y - start.y;
                if dy.abs() <= eps {
                    if (y - start.y).abs() <= eps {
                        take(start.z, f64::INFINITY);
                        take(end.z, f64::INFINITY);
                    }
                    continue;
                }
                let t = (y - start.y) / dy;
                if (-1e-12..=1.0 + 1e-12).contains(&t) {
                    take(start.z + t.clamp(0.0, 1.0) * (end.z - start.z), (end.z - start.z) / dy);
                }
            }
            Segment::Arc { center, semi_y, semi_z, start_angle, end_angle } => {
                let c = (y - center.y) / semi_y;
                if c.abs() > 1.0 + 1e-12 {
                    continue;
                }
                let t0 = c.clamp(-1.0, 1.0).acos();
                let tau = std::f64::consts::TAU;
                for base in [t0, -t0] {
                    // every 2π shift of the crossing angle inside the arc's range
                    let mut t = base + tau * ((start_angle - base) / tau).ceil();
                    if t - tau >= start_angle - 1e-12 {
                        t -= tau;
                    }
                    while t <= end_angle + 1e-12 {
                        if t >= start_angle - 1e-12 {
                            let (s, co) = t.sin_cos();
                            take(center.z + semi_z * s, -semi_z * co / (semi_y * s));
                        }
                        t += tau;
                    }
                }
            }
        }
    }
    lo.0.is_finite().then_some((lo.0, lo.1, hi.0, hi.1))
}

/// One y-interval of the liquid whose columns have the same kind of top.
#[derive(Debug, Clone, Copy)]
pub(super) struct Piece {
    y0: f64,
    y1: f64,
    /// The top of every column is the free surface (else the upper wall).
    pub(super) top_is_surface: bool,
    /// The end columns are points (then Y'(ξ) → 0 there, which keeps the pulled-back
    /// solution smooth where the wall is vertical at the contact point).
    degenerate: (bool, bool),
    /// Elements along ξ.
    pub(super) elements: usize,
}

/// Column geometry at one ξ of a piece.
#[derive(Debug, Clone, Copy)]
pub(super) struct ColumnGeometry {
    /// y, m.
    pub(super) y: f64,
    /// dy/dξ, m.
    pub(super) y_xi: f64,
    /// z of the column bottom and top, m.
    pub(super) z_low: f64,
    pub(super) z_top: f64,
    /// d z_low / dy and d z_top / dy.
    pub(super) slope_low: f64,
    pub(super) slope_top: f64,
}

impl Piece {
    /// y = Y(ξ), ξ in [0, 1], graded so that dY/dξ = 0 at degenerate ends.
    fn map(&self, xi: f64) -> (f64, f64) {
        use std::f64::consts::{FRAC_PI_2, PI};
        let (g, dg) = match self.degenerate {
            (true, true) => (0.5 * (1.0 - (PI * xi).cos()), 0.5 * PI * (PI * xi).sin()),
            (true, false) => (1.0 - (FRAC_PI_2 * xi).cos(), FRAC_PI_2 * (FRAC_PI_2 * xi).sin()),
            (false, true) => ((FRAC_PI_2 * xi).sin(), FRAC_PI_2 * (FRAC_PI_2 * xi).cos()),
            (false, false) => (xi, 1.0),
        };
        let w = self.y1 - self.y0;
        (self.y0 + w * g, w * dg)
    }

    /// The column at ξ (an interior point of the piece).
    pub(super) fn column(&self, section: &Section, surface_z: f64, xi: f64) -> Option<ColumnGeometry> {
        let (y, y_xi) = self.map(xi);
        let (z_low, slope_low, z_high, slope_high) = wall_column(section, y)?;
        let (z_top, slope_top) = if self.top_is_surface { (surface_z, 0.0) } else { (z_high, slope_high) };
        Some(ColumnGeometry { y, y_xi, z_low, z_top, slope_low, slope_top })
    }

    /// Whether the end column (0: ξ = 0, 1: ξ = 1) is a point.
    pub(super) fn end_is_point(&self, end: usize) -> bool {
        if end == 0 { self.degenerate.0 } else { self.degenerate.1 }
    }
}

/// Split the liquid below the level surface z = `surface_z`, whose chord meets the wall at
/// y = `chord.0` < `chord.1`, into pieces: the free-surface part between the chord ends and,
/// where the wall overhangs the surface (the section is widest below it), a side part whose
/// columns end at the upper wall. `elements` are distributed by width (at least 2 each).
pub(super) fn pieces(section: &Section, surface_z: f64, chord: (f64, f64), elements: usize) -> Option<Vec<Piece>> {
    let (ymin, ymax) = section.y_range();
    let (tol_y, tol_z) = (THIN * section.width(), THIN * section.height());
    let height_at = |y: f64, surface_top: bool| -> Option<f64> {
        let (zl, _, zh, _) = wall_column(section, y)?;
        Some(if surface_top { surface_z - zl } else { zh - zl })
    };
    let side = |y_extreme: f64, y_chord: f64| -> Option<bool> {
        Some((y_chord - y_extreme).abs() > tol_y && wall_column(section, y_extreme)?.0 < surface_z - tol_z)
    };
    let mut bounds: Vec<(f64, f64, bool)> = Vec::new();
    if side(ymin, chord.0)? {
        bounds.push((ymin, chord.0, false));
    }
    bounds.push((chord.0, chord.1, true));
    if side(ymax, chord.1)? {
        bounds.push((chord.1, ymax, false));
    }
    let total: f64 = bounds.iter().map(|b| b.1 - b.0).sum();
    let mut out = Vec::with_capacity(bounds.len());
    for &(y0, y1, top_is_surface) in &bounds {
        let d0 = height_at(y0, top_is_surface)? < tol_z;
        let d1 = height_at(y1, top_is_surface)? < tol_z;
        let share = ((y1 - y0) / total * elements as f64).round() as usize;
        out.push(Piece { y0, y1, top_is_surface, degenerate: (d0, d1), elements: share.max(2) });
    }
    Some(out)
}

/// Node numbering of the mapped grid: global columns (pieces share their end columns), each
/// with `2 deep + 1` nodes, or one node when the column is a point.
#[derive(Debug, Clone)]
pub(super) struct Grid {
    pub(super) pieces: Vec<Piece>,
    /// Elements through the depth (s direction).
    pub(super) deep: usize,
    /// First global column of each piece.
    pub(super) first_column: Vec<usize>,
    /// `node[c][j]`: the node of column c at depth row j (rows 0..=2 deep, bottom to top).
    pub(super) node: Vec<Vec<usize>>,
    /// Nodes on the free surface.
    pub(super) on_surface: Vec<bool>,
}

impl Grid {
    /// Number the nodes of `pieces` with `deep` elements through the depth.
    pub(super) fn new(pieces: Vec<Piece>, deep: usize) -> Self {
        let rows = 2 * deep + 1;
        let mut first_column = Vec::with_capacity(pieces.len());
        let mut point_column = Vec::new();
        let mut surface_column = Vec::new();
        for (p, piece) in pieces.iter().enumerate() {
            first_column.push(point_column.len().saturating_sub(usize::from(p > 0)));
            if p == 0 {
                point_column.push(piece.end_is_point(0));
                surface_column.push(piece.top_is_surface);
            } else {
                let last = point_column.len() - 1;
                point_column[last] = point_column[last] && piece.end_is_point(0);
                surface_column[last] = surface_column[last] || piece.top_is_surface;
            }
            for c in 1..=2 * piece.elements {
                point_column.push(c == 2 * piece.elements && piece.end_is_point(1));
                surface_column.push(piece.top_is_surface);
            }
        }
        let (mut node, mut on_surface) = (Vec::with_capacity(point_column.len()), Vec::new());
        for (c, &point) in point_column.iter().enumerate() {
            let first = on_surface.len();
            if point {
                on_surface.push(surface_column[c]);
                node.push(vec![first; rows]);
            } else {
                on_surface.extend((0..rows).map(|j| j == rows - 1 && surface_column[c]));
                node.push((first..first + rows).collect());
            }
        }
        Self { pieces, deep, first_column, node, on_surface }
    }
}

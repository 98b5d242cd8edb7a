//! PNG plotting helpers shared by the CLI analyses and the FMU packaging (`model.png`).
//!
//! Bitmap backend of `plotters`; text uses the embedded DejaVu Sans font (assets/, Bitstream
//! Vera / DejaVu licence in assets/DejaVuSans.LICENSE), so no system font is needed.
#![forbid(unsafe_code)]

use crate::geometry::{HalfPlane, Section, Vec2};
use plotters::prelude::*;
use plotters::style::FontStyle;
use std::path::Path;
use thiserror::Error;

static FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");

#[derive(Debug, Error)]
pub enum PlotError {
    #[error("plot {path}: no data to plot ({what})")]
    NoData { path: String, what: String },
    #[error("plot {path}: non-finite value {value} in series {series:?}")]
    NonFinite { path: String, series: String, value: f64 },
    #[error("plot {path}: {reason}")]
    Backend { path: String, reason: String },
}

/// One curve: a label for the legend and (x, y) points.
#[derive(Debug, Clone, Default)]
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
}

impl Series {
    pub fn new(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self { label: label.into(), points }
    }
}

/// One panel of a multi-panel figure.
#[derive(Debug, Clone, Default)]
pub struct Panel {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
}

fn register_font() {
    // Registering the same bytes again is harmless; the registry belongs to plotters.
    let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
}

fn backend_err<E: std::fmt::Display>(path: &Path) -> impl Fn(E) -> PlotError + '_ {
    move |e| PlotError::Backend { path: path.display().to_string(), reason: e.to_string() }
}

fn palette(i: usize) -> RGBColor {
    const C: [RGBColor; 10] = [
        RGBColor(31, 119, 180),
        RGBColor(255, 127, 14),
        RGBColor(44, 160, 44),
        RGBColor(214, 39, 40),
        RGBColor(148, 103, 189),
        RGBColor(140, 86, 75),
        RGBColor(227, 119, 194),
        RGBColor(127, 127, 127),
        RGBColor(188, 189, 34),
        RGBColor(23, 190, 207),
    ];
    C[i % C.len()]
}

fn bounds(path: &Path, series: &[Series]) -> Result<((f64, f64), (f64, f64)), PlotError> {
    let mut xr = (f64::INFINITY, f64::NEG_INFINITY);
    let mut yr = (f64::INFINITY, f64::NEG_INFINITY);
    for s in series {
        for &(x, y) in &s.points {
            for v in [x, y] {
                if !v.is_finite() {
                    return Err(PlotError::NonFinite { path: path.display().to_string(), series: s.label.clone(), value: v });
                }
            }
            xr = (xr.0.min(x), xr.1.max(x));
            yr = (yr.0.min(y), yr.1.max(y));
        }
    }
    if !xr.0.is_finite() {
        return Err(PlotError::NoData { path: path.display().to_string(), what: "all series are empty".into() });
    }
    let pad = |r: (f64, f64)| {
        let w = (r.1 - r.0).abs();
        let p = if w > 0.0 { 0.05 * w } else { 0.5 * r.0.abs().max(1e-3) };
        (r.0 - p, r.1 + p)
    };
    Ok((pad(xr), pad(yr)))
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    path: &Path,
    panel: &Panel,
) -> Result<(), PlotError>
where
    DB::ErrorType: 'static,
{
    let ((x0, x1), (y0, y1)) = bounds(path, &panel.series)?;
    let err = backend_err(path);
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(&err)?;
    chart
        .configure_mesh()
        .x_desc(panel.x_label.as_str())
        .y_desc(panel.y_label.as_str())
        .label_style(("sans-serif", 14))
        .draw()
        .map_err(&err)?;
    let mut labelled = false;
    for (i, s) in panel.series.iter().enumerate() {
        let color = palette(i);
        let drawn = chart.draw_series(LineSeries::new(s.points.iter().copied(), color.stroke_width(2))).map_err(&err)?;
        if !s.label.is_empty() {
            labelled = true;
            drawn.label(s.label.clone()).legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2)));
        }
    }
    if labelled {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 13))
            .draw()
            .map_err(&err)?;
    }
    Ok(())
}

/// A single line chart with a legend.
pub fn line_chart(path: &Path, title: &str, x_label: &str, y_label: &str, series: &[Series]) -> Result<(), PlotError> {
    let panel = Panel { title: title.into(), x_label: x_label.into(), y_label: y_label.into(), series: series.to_vec() };
    panels(path, "", std::slice::from_ref(&panel), 1)
}

/// A grid of line charts, `columns` wide, with an optional overall title.
pub fn panels(path: &Path, title: &str, panels: &[Panel], columns: usize) -> Result<(), PlotError> {
    if panels.is_empty() {
        return Err(PlotError::NoData { path: path.display().to_string(), what: "no panels".into() });
    }
    register_font();
    let columns = columns.clamp(1, panels.len());
    let rows = panels.len().div_ceil(columns);
    let (w, h) = (560 * columns as u32, 420 * rows as u32 + if title.is_empty() { 0 } else { 40 });
    let root = BitMapBackend::new(path, (w, h)).into_drawing_area();
    let err = backend_err(path);
    root.fill(&WHITE).map_err(&err)?;
    let body = if title.is_empty() {
        root.clone()
    } else {
        root.titled(title, ("sans-serif", 24)).map_err(&err)?
    };
    let cells = body.split_evenly((rows, columns));
    for (cell, panel) in cells.iter().zip(panels) {
        draw_panel(cell, path, panel)?;
    }
    root.present().map_err(&err)?;
    Ok(())
}

/// Drawing of a cross-section (equal axis scales) with an optional free-surface chord and
/// labelled marks (e.g. the liquid c.g.).
pub fn section_drawing(path: &Path, title: &str, section: &Section, surface: Option<(Vec2, Vec2)>, marks: &[(String, Vec2)]) -> Result<(), PlotError> {
    draw_section(path, title, section, surface.map(Surface::Chord), marks)
}

/// As [`section_drawing`], with the wetted region of `liquid` filled.
pub fn section_with_liquid(path: &Path, title: &str, section: &Section, liquid: HalfPlane, marks: &[(String, Vec2)]) -> Result<(), PlotError> {
    draw_section(path, title, section, Some(Surface::Liquid(liquid)), marks)
}

enum Surface {
    Chord((Vec2, Vec2)),
    Liquid(HalfPlane),
}

fn draw_section(path: &Path, title: &str, section: &Section, surface: Option<Surface>, marks: &[(String, Vec2)]) -> Result<(), PlotError> {
    register_font();
    let err = backend_err(path);
    let (ylo, yhi) = section.y_range();
    let (zlo, zhi) = section.z_range();
    let span = (yhi - ylo).max(zhi - zlo) * 1.15;
    let (yc, zc) = (0.5 * (ylo + yhi), 0.5 * (zlo + zhi));
    let root = BitMapBackend::new(path, (640, 640)).into_drawing_area();
    root.fill(&WHITE).map_err(&err)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d((yc + 0.5 * span)..(yc - 0.5 * span), (zc - 0.5 * span)..(zc + 0.5 * span))
        .map_err(&err)?;
    chart
        .configure_mesh()
        .x_desc("y (m, positive left; seen from behind)")
        .y_desc("z (m)")
        .label_style(("sans-serif", 13))
        .draw()
        .map_err(&err)?;
    let mut boundary: Vec<(f64, f64)> = section.sample_boundary(360).into_iter().map(|p| (p.y, p.z)).collect();
    if let Some(first) = boundary.first().copied() {
        boundary.push(first);
    }
    let mut chord = None;
    match surface {
        Some(Surface::Liquid(hp)) => {
            let clip = section.clip(hp);
            // Wetted polygon: boundary samples inside the half-plane, in order, plus the chord.
            let pts: Vec<(f64, f64)> = section
                .sample_boundary(192)
                .into_iter()
                .filter(|p| hp.normal.dot(*p) <= hp.offset)
                .map(|p| (p.y, p.z))
                .collect();
            let mut poly = pts;
            if let Some((a, b)) = clip.surface {
                // order the chord end points so that the polygon closes without crossing
                let dir = Vec2::new(hp.normal.z, -hp.normal.y);
                let mut ends = [a, b];
                ends.sort_by(|p, q| dir.dot(*p).total_cmp(&dir.dot(*q)));
                poly = order_around(poly, &ends);
                chord = Some((a, b));
            }
            if !poly.is_empty() {
                chart
                    .draw_series(std::iter::once(Polygon::new(poly, RGBColor(120, 170, 230).mix(0.6).filled())))
                    .map_err(&err)?;
            }
        }
        Some(Surface::Chord(c)) => chord = Some(c),
        None => {}
    }
    chart.draw_series(LineSeries::new(boundary, BLACK.stroke_width(2))).map_err(&err)?;
    if let Some((a, b)) = chord {
        chart.draw_series(LineSeries::new(vec![(a.y, a.z), (b.y, b.z)], RGBColor(20, 60, 200).stroke_width(2))).map_err(&err)?;
    }
    for (i, (label, p)) in marks.iter().enumerate() {
        let color = palette(i + 3);
        chart
            .draw_series(std::iter::once(Circle::new((p.y, p.z), 5, color.filled())))
            .map_err(&err)?
            .label(label.clone())
            .legend(move |(x, y)| Circle::new((x + 8, y), 5, color.filled()));
    }
    if !marks.is_empty() {
        chart.configure_series_labels().background_style(WHITE.mix(0.85)).border_style(BLACK).label_font(("sans-serif", 13)).draw().map_err(&err)?;
    }
    root.present().map_err(&err)?;
    Ok(())
}

/// Sort points by angle about their mean, inserting the chord end points, so the wetted
/// region (convex) is drawn as a simple polygon.
fn order_around(mut pts: Vec<(f64, f64)>, ends: &[Vec2; 2]) -> Vec<(f64, f64)> {
    pts.push((ends[0].y, ends[0].z));
    pts.push((ends[1].y, ends[1].z));
    let n = pts.len() as f64;
    let (my, mz) = pts.iter().fold((0.0, 0.0), |(a, b), p| (a + p.0 / n, b + p.1 / n));
    pts.sort_by(|p, q| (p.1 - mz).atan2(p.0 - my).total_cmp(&(q.1 - mz).atan2(q.0 - my)));
    pts
}

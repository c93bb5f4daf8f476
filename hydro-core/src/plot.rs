//! Plots of result signals as PNG or SVG, with no system libraries: plotters'
//! pure-Rust text path and the embedded DejaVu Sans font (Bitstream Vera
//! licence, `assets/DejaVu-LICENSE`).

use std::path::Path;
use std::sync::Once;

use plotters::prelude::*;

static FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");

fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

/// One curve.
pub struct Series<'a> {
    /// Legend label.
    pub label: &'a str,
    /// Abscissae.
    pub x: &'a [f64],
    /// Ordinates.
    pub y: &'a [f64],
}

impl<'a> Series<'a> {
    /// A curve `label` through the points (x, y).
    pub fn new(label: &'a str, x: &'a [f64], y: &'a [f64]) -> Self {
        Series { label, x, y }
    }
}

/// A plot panel.
pub struct Panel<'a> {
    /// Title.
    pub title: &'a str,
    /// X-axis label with unit.
    pub x_label: &'a str,
    /// Y-axis label with unit.
    pub y_label: &'a str,
    /// Curves.
    pub series: Vec<Series<'a>>,
}

fn range(v: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = v
        .filter(|x| x.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x), b.max(x))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo < 1e-300 {
        return (lo - 0.5, hi + 0.5);
    }
    let pad = 0.05 * (hi - lo);
    (lo - pad, hi + pad)
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    panels: &[Panel],
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let areas = root.split_evenly((panels.len().max(1), 1));
    let colors = [BLUE, RED, GREEN, MAGENTA, CYAN, BLACK];
    for (area, p) in areas.iter().zip(panels) {
        let (x0, x1) = range(p.series.iter().flat_map(|s| s.x.iter().copied()));
        let (y0, y1) = range(p.series.iter().flat_map(|s| s.y.iter().copied()));
        let mut chart = ChartBuilder::on(area)
            .caption(p.title, ("sans-serif", 20))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .x_desc(p.x_label)
            .y_desc(p.y_label)
            .label_style(("sans-serif", 14))
            .draw()
            .map_err(|e| e.to_string())?;
        for (k, s) in p.series.iter().enumerate() {
            let c = colors[k % colors.len()];
            chart
                // one pixel: plotters' thick lines draw spikes past the chart
                // on near-vertical segments (a friction torque's jumps)
                .draw_series(LineSeries::new(
                    s.x.iter().copied().zip(s.y.iter().copied()),
                    c.stroke_width(1),
                ))
                .map_err(|e| e.to_string())?
                .label(s.label)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                });
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .label_font(("sans-serif", 14))
            .draw()
            .map_err(|e| e.to_string())?;
    }
    root.present().map_err(|e| e.to_string())
}

/// Writes the panels, stacked, to `path` (`.svg` gives SVG, anything else PNG).
pub fn plot(path: &Path, panels: &[Panel]) -> Result<(), String> {
    register_font();
    let h = 360 * panels.len().max(1) as u32;
    if path.extension().is_some_and(|e| e == "svg") {
        draw(SVGBackend::new(path, (900, h)).into_drawing_area(), panels)
    } else {
        draw(
            BitMapBackend::new(path, (900, h)).into_drawing_area(),
            panels,
        )
    }
}

//! Plots of probe traces: one panel per probe, one line per component, against time.
//! Labels need a TrueType font (DejaVu Sans or Liberation Sans from the usual system
//! paths); without one, SVG plots are drawn without labels and PNG plots are refused.

use crate::ir::Model;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

const FONTS: &[&str] = &[
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
];

/// Plot `data[p]` (`steps × size` of probe p) to an .svg or .png file.
pub fn probes(model: &Model, data: &[&[f64]], steps: usize, path: &Path) -> Result<(), String> {
    let panels = model.probes.len().max(1);
    let size = (1000, (220 * panels as u32).clamp(300, 4000));
    let ext = path.extension().and_then(|e| e.to_str());
    if !matches!(ext, Some("svg" | "png")) {
        return Err("the plot file must end in .svg or .png".into());
    }
    let labels = register_font();
    if ext == Some("svg") {
        let root = SVGBackend::new(path, size).into_drawing_area();
        draw(&root, model, data, steps, labels)
    } else if labels {
        let root = BitMapBackend::new(path, size).into_drawing_area();
        draw(&root, model, data, steps, labels)
    } else {
        Err("PNG plots need a TrueType font (DejaVu Sans or Liberation Sans); write .svg instead".into())
    }
}

/// Register the first system font found, once; false if there is none.
fn register_font() -> bool {
    static FONT: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *FONT.get_or_init(|| {
        let Some(bytes) = FONTS.iter().find_map(|p| std::fs::read(p).ok()) else { return false };
        // plotters keeps a 'static reference; the font lives as long as the process.
        let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
        plotters::style::register_font("sans-serif", FontStyle::Normal, bytes).is_ok()
    })
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    model: &Model,
    data: &[&[f64]],
    steps: usize,
    labels: bool,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(err)?;
    let areas = root.split_evenly((model.probes.len().max(1), 1));
    let t_end = steps as f64 * model.dt;
    for ((p, d), area) in model.probes.iter().zip(data).zip(&areas) {
        let (mut lo, mut hi) = d.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
        if !lo.is_finite() || !hi.is_finite() {
            (lo, hi) = (0.0, 1.0);
        }
        if hi - lo < 1e-9 {
            lo -= 0.5;
            hi += 0.5;
        }
        let pad = 0.05 * (hi - lo);
        let mut builder = ChartBuilder::on(area);
        builder.margin(8);
        if labels {
            builder.caption(&p.name, ("sans-serif", 16)).x_label_area_size(28).y_label_area_size(52);
        }
        let mut chart = builder.build_cartesian_2d(0.0..t_end.max(model.dt), (lo - pad)..(hi + pad)).map_err(err)?;
        if labels {
            chart.configure_mesh().x_desc("t [s]").light_line_style(WHITE.mix(0.0)).draw().map_err(err)?;
        }
        for k in 0..p.size.min(24) {
            let colour = Palette99::pick(k);
            let points = (0..steps).map(|s| ((s + 1) as f64 * model.dt, d[s * p.size + k]));
            chart.draw_series(LineSeries::new(points, colour.stroke_width(1))).map_err(err)?;
        }
    }
    root.present().map_err(err)?;
    Ok(())
}

//! Plots of probe traces: one panel per probe, one line per component, against time.
//! SVG needs nothing else; PNG needs a TrueType font for the labels (DejaVu Sans or
//! Liberation Sans from the usual system paths).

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
    match path.extension().and_then(|e| e.to_str()) {
        Some("svg") => {
            let root = SVGBackend::new(path, size).into_drawing_area();
            draw(&root, model, data, steps)
        }
        Some("png") => {
            let font = FONTS
                .iter()
                .find_map(|p| std::fs::read(p).ok())
                .ok_or("PNG plots need a TrueType font (DejaVu Sans); write .svg instead")?;
            let leaked: &'static [u8] = Box::leak(font.into_boxed_slice());
            plotters::style::register_font("sans-serif", FontStyle::Normal, leaked)
                .map_err(|_| "the font cannot be read")?;
            let root = BitMapBackend::new(path, size).into_drawing_area();
            draw(&root, model, data, steps)
        }
        _ => Err("the plot file must end in .svg or .png".into()),
    }
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    model: &Model,
    data: &[&[f64]],
    steps: usize,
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
        let mut chart = ChartBuilder::on(area)
            .caption(&p.name, ("sans-serif", 16))
            .margin(8)
            .x_label_area_size(28)
            .y_label_area_size(52)
            .build_cartesian_2d(0.0..t_end.max(model.dt), (lo - pad)..(hi + pad))
            .map_err(err)?;
        chart.configure_mesh().x_desc("t [s]").light_line_style(WHITE.mix(0.0)).draw().map_err(err)?;
        for k in 0..p.size.min(24) {
            let colour = Palette99::pick(k);
            let points = (0..steps).map(|s| ((s + 1) as f64 * model.dt, d[s * p.size + k]));
            chart.draw_series(LineSeries::new(points, colour.stroke_width(1))).map_err(err)?;
        }
    }
    root.present().map_err(err)?;
    Ok(())
}

//! Plots against time: stacked panels of named lines (`panels`), and probe traces, one
//! panel per probe and one line per component (`probes`).
//! Labels need a TrueType font (DejaVu Sans or Liberation Sans from the usual system
//! paths); without one, SVG plots are drawn without labels and PNG plots are refused.

use plotters::coord::Shift;
use plotters::prelude::*;
use snnc::ir::Model;
use std::path::Path;

const FONTS: &[&str] = &[
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
];

/// Plot `data[p]` (`steps × size` of probe p) to an .svg or .png file.
/// Plot every probe; `data` holds `steps` samples each, `dt` apart.
pub fn probes(model: &Model, data: &[&[f64]], steps: usize, dt: f64, path: &Path) -> Result<(), String> {
    let list: Vec<Panel> = model
        .probes
        .iter()
        .zip(data)
        .map(|(p, d)| Panel {
            title: p.name.clone(),
            lines: (0..p.size.min(24))
                .map(|k| Line {
                    name: format!("{}[{k}]", p.name),
                    values: (0..steps).map(|s| d[s * p.size + k]).collect(),
                    secondary: false,
                })
                .collect(),
            legend: false,
        })
        .collect();
    panels(&list, dt, path)
}

/// One panel: a title and named lines over time.
pub struct Panel {
    pub title: String,
    pub lines: Vec<Line>,
    /// Name the primary lines in a legend.
    pub legend: bool,
}

/// Samples `values[i]` at time `(i + 1) · dt`.
pub struct Line {
    pub name: String,
    pub values: Vec<f64>,
    /// Drawn thin in the colour of the primary line before it (a command, a target).
    pub secondary: bool,
}

/// Whether `path` can take a plot: it ends in .svg, or in .png with a font at hand.
/// Checked before a long run, so that the run is not lost to a bad name.
pub fn check_path(path: &Path) -> Result<(), String> {
    match path.extension().and_then(|e| e.to_str()) {
        Some("svg") => Ok(()),
        Some("png") if register_font() => Ok(()),
        Some("png") => {
            Err("PNG plots need a TrueType font (DejaVu Sans or Liberation Sans); write .svg instead".into())
        }
        _ => Err(format!("{}: the plot file must end in .svg or .png", path.display())),
    }
}

/// Draw `panels` stacked, over `dt`-spaced samples, to an .svg or .png file. The plot is
/// drawn in a private temporary directory and then written by
/// `snnc_runtime::files::write_file` (plotters would replace a device or a symlink).
pub fn panels(panels: &[Panel], dt: f64, path: &Path) -> Result<(), String> {
    check_path(path)?;
    let size = (1100, (240 * panels.len().max(1) as u32).clamp(300, 4000));
    let labels = register_font();
    let scratch = tempfile::tempdir().map_err(|e| format!("no temporary directory: {e}"))?;
    let drawn = scratch.path().join(path.file_name().unwrap_or("plot".as_ref()));
    match path.extension().and_then(|e| e.to_str()) {
        Some("svg") => draw(&SVGBackend::new(&drawn, size).into_drawing_area(), panels, dt, labels)?,
        _ => draw(&BitMapBackend::new(&drawn, size).into_drawing_area(), panels, dt, labels)?,
    }
    let bytes = std::fs::read(&drawn).map_err(|e| e.to_string())?;
    snnc_runtime::files::write_file(path, &bytes).map_err(|e| e.to_string())
}

/// Register the first system font found, once; false if there is none.
pub fn register_font() -> bool {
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
    panels: &[Panel],
    dt: f64,
    labels: bool,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(err)?;
    let areas = root.split_evenly((panels.len().max(1), 1));
    for (p, area) in panels.iter().zip(&areas) {
        let n = p.lines.iter().map(|l| l.values.len()).max().unwrap_or(0);
        let (mut lo, mut hi) = p
            .lines
            .iter()
            .flat_map(|l| l.values.iter())
            .filter(|v| v.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
        if !lo.is_finite() {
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
            builder.caption(&p.title, ("sans-serif", 16)).x_label_area_size(28).y_label_area_size(52);
        }
        let t_end = (n as f64 * dt).max(dt);
        let mut chart = builder.build_cartesian_2d(0.0..t_end, (lo - pad)..(hi + pad)).map_err(err)?;
        if labels {
            chart.configure_mesh().x_desc("t [s]").light_line_style(WHITE.mix(0.0)).draw().map_err(err)?;
        }
        let mut colour_index = 0;
        for (k, line) in p.lines.iter().enumerate() {
            if !line.secondary && k > 0 {
                colour_index += 1;
            }
            let colour = Palette99::pick(colour_index);
            let style = colour.stroke_width(if line.secondary { 1 } else { 2 });
            let points = line.values.iter().enumerate().map(|(i, &y)| ((i + 1) as f64 * dt, y));
            let series = chart.draw_series(LineSeries::new(points, style)).map_err(err)?;
            if labels && p.legend && !line.secondary {
                series
                    .label(line.name.clone())
                    .legend(move |(x, y)| PathElement::new([(x, y), (x + 16, y)], colour.stroke_width(2)));
            }
        }
        if labels && p.legend {
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK.mix(0.3))
                .position(SeriesLabelPosition::UpperRight)
                .draw()
                .map_err(err)?;
        }
    }
    root.present().map_err(err)?;
    Ok(())
}

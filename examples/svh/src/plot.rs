//! Plots of a closed-loop run: joint positions and commands, efforts and their targets,
//! contact signals, and the control error, for the effort-controlled joints.

use crate::episode::Run;
use plotters::prelude::*;
use std::path::Path;

const FONTS: &[&str] = &[
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
];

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

/// One panel: a title and named lines over time.
pub struct Panel {
    pub title: String,
    pub lines: Vec<(String, Vec<f64>)>,
}

/// The standard panels of a grasp: per joint in `joints`, position and command, effort
/// and target, contact, control error (target − effort, filtered as the controller sees it).
pub fn grasp_panels(run: &Run, joints: &[String], targets: &[f64]) -> Vec<Panel> {
    let col = |f: &dyn Fn(&crate::episode::Sample) -> f64| run.samples.iter().map(f).collect::<Vec<f64>>();
    let mut pos = Panel { title: "joint position (solid) and command [rad]".into(), lines: vec![] };
    let mut eff = Panel { title: "effort and target".into(), lines: vec![] };
    let mut con = Panel { title: "contact signal".into(), lines: vec![] };
    let mut err = Panel { title: "control error (target - effort, 100 ms mean)".into(), lines: vec![] };
    for (j, target) in joints.iter().zip(targets) {
        let Some(k) = run.joint(j) else { continue };
        let short = j.trim_start_matches("Right_Hand_").to_string();
        pos.lines.push((short.clone(), col(&|s| s.position[k])));
        pos.lines.push((format!("{short} cmd"), col(&|s| s.command[k])));
        eff.lines.push((short.clone(), col(&|s| s.effort[k])));
        eff.lines.push((format!("{short} target"), vec![*target; run.samples.len()]));
        if let Some(c) = run.probe(&format!("contact[{j}]")) {
            con.lines.push((short.clone(), c));
        }
        err.lines.push((short, crate::report::moving_mean(&col(&|s| target - s.effort[k]), 100)));
    }
    vec![pos, eff, con, err]
}

/// Draw panels stacked over time `dt`-spaced samples to an .svg or .png file.
pub fn draw(panels: &[Panel], dt: f64, path: &Path) -> Result<(), String> {
    let ext = path.extension().and_then(|e| e.to_str());
    let size = (1100, 240 * panels.len().max(1) as u32);
    let labels = register_font();
    match ext {
        Some("svg") => render(&SVGBackend::new(path, size).into_drawing_area(), panels, dt, labels),
        Some("png") if labels => render(&BitMapBackend::new(path, size).into_drawing_area(), panels, dt, labels),
        Some("png") => Err("PNG plots need a TrueType font (DejaVu Sans); write .svg instead".into()),
        _ => Err(format!("{}: the plot file must end in .svg or .png", path.display())),
    }
}

fn render<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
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
        let n = p.lines.iter().map(|l| l.1.len()).max().unwrap_or(0);
        let (mut lo, mut hi) = p
            .lines
            .iter()
            .flat_map(|l| l.1.iter())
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
        let mut b = ChartBuilder::on(area);
        b.margin(8);
        if labels {
            b.caption(&p.title, ("sans-serif", 16)).x_label_area_size(28).y_label_area_size(52);
        }
        let t_end = (n as f64 * dt).max(dt);
        let mut chart = b.build_cartesian_2d(0.0..t_end, (lo - pad)..(hi + pad)).map_err(err)?;
        if labels {
            chart.configure_mesh().x_desc("t [s]").light_line_style(WHITE.mix(0.0)).draw().map_err(err)?;
        }
        let mut joint = 0;
        for (k, (name, ys)) in p.lines.iter().enumerate() {
            // A joint's second line (command, target) is drawn thin in the same colour.
            let secondary = k > 0 && (name.ends_with(" cmd") || name.ends_with(" target"));
            if !secondary && k > 0 {
                joint += 1;
            }
            let colour = Palette99::pick(joint);
            let style = colour.stroke_width(if secondary { 1 } else { 2 });
            let points = ys.iter().enumerate().map(|(i, &y)| ((i + 1) as f64 * dt, y));
            let s = chart.draw_series(LineSeries::new(points, style)).map_err(err)?;
            if labels && !secondary {
                s.label(name.clone())
                    .legend(move |(x, y)| PathElement::new([(x, y), (x + 16, y)], colour.stroke_width(2)));
            }
        }
        if labels {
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

//! PNG plots of recorded signals: one panel per component and unit, time on x, a legend.
//!
//! Text needs a TrueType font at run time (plotters' ab_glyph backend): `MRSIM_FONT`, else
//! DejaVu Sans or Liberation Sans from the usual system paths; without one, a clear error.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use plotters::prelude::*;
use plotters::style::FontStyle;

use crate::recorder::MemoryRecorder;
use crate::system::VarType;

/// Width of the image, px.
pub const WIDTH: u32 = 1200;
/// Height of the image for up to four panels, px (each further panel adds 200).
pub const HEIGHT: u32 = 800;
/// Line colours (Tableau 10: distinct on white, including for common colour blindness).
const COLORS: [RGBColor; 10] = [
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
/// Points drawn per series at most (longer runs are decimated evenly).
const MAX_POINTS: usize = 4000;

const FONT_PATHS: &[&str] = &[
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
    "/System/Library/Fonts/Supplemental/Arial.ttf",
    "C:\\Windows\\Fonts\\arial.ttf",
];

/// The plot could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("plot `{path}`: {message}")]
pub struct PlotError {
    /// The PNG that was to be written.
    pub path: PathBuf,
    /// Why not.
    pub message: String,
}

/// Largest font file read (DejaVuSans is 0.7 MB).
const MAX_FONT_BYTES: u64 = 64 << 20;

/// Loads and registers the font once per process; the error says where it looked.
fn font() -> Result<(), String> {
    static FONT: OnceLock<Result<(), String>> = OnceLock::new();
    FONT.get_or_init(|| {
        let from_env = std::env::var_os("MRSIM_FONT").map(PathBuf::from);
        let candidates = from_env
            .iter()
            .cloned()
            .chain(FONT_PATHS.iter().map(PathBuf::from));
        for path in candidates {
            let bytes = match crate::input::read_bounded(&path, MAX_FONT_BYTES) {
                Ok(bytes) => bytes,
                // A font the user named explicitly says why it was not used.
                Err(e) if from_env.as_ref() == Some(&path) && path.exists() => {
                    return Err(format!("MRSIM_FONT `{}`: {e}", path.display()));
                }
                Err(_) => continue,
            };
            // plotters keeps fonts for the whole process; this runs once.
            let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
            return plotters::style::register_font("sans-serif", FontStyle::Normal, bytes)
                .map_err(|_| format!("`{}` is not a usable TrueType font", path.display()));
        }
        Err(format!(
            "no TrueType font found (tried $MRSIM_FONT and {}); install fonts-dejavu-core or set \
             MRSIM_FONT to a .ttf file",
            FONT_PATHS.join(", ")
        ))
    })
    .clone()
}

/// A panel: title, y label, and the indices of its signals.
pub(crate) fn panels(rec: &MemoryRecorder) -> Vec<(String, String, Vec<usize>)> {
    let mut out: Vec<(String, String, Vec<usize>)> = Vec::new();
    for (j, s) in rec.signals.iter().enumerate() {
        if s.ty == VarType::String {
            continue; // text, not a curve
        }
        let comp = s.name.split('.').next().unwrap_or(&s.name);
        let unit = s.unit.clone().unwrap_or_default();
        let title = if unit.is_empty() {
            comp.to_string()
        } else {
            format!("{comp} [{unit}]")
        };
        let ylabel = if unit.is_empty() {
            "value".to_string()
        } else {
            format!("value [{unit}]")
        };
        match out.iter_mut().find(|p| p.0 == title) {
            Some(p) => p.2.push(j),
            None => out.push((title, ylabel, vec![j])),
        }
    }
    out
}

/// Finite y range of some columns, padded so a constant signal still gets a visible axis.
fn y_range(rec: &MemoryRecorder, cols: &[usize]) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for &j in cols {
        for &v in rec.columns[j].iter().filter(|v| v.is_finite()) {
            lo = lo.min(v);
            hi = hi.max(v);
        }
    }
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let pad = if hi > lo {
        (hi - lo) * 0.05
    } else {
        lo.abs().max(1.0) * 0.1
    };
    (lo - pad, hi + pad)
}

/// Writes a PNG of every recorded signal to `path`: one panel per component and unit, axes
/// labelled `time [s]` and `value [unit]`, a legend per panel.
pub fn plot(path: &Path, rec: &MemoryRecorder) -> Result<(), PlotError> {
    let fail = |message: String| PlotError {
        path: path.to_path_buf(),
        message,
    };
    if rec.signals.iter().all(|s| s.ty == VarType::String) {
        return Err(fail("no numeric signals were recorded".into()));
    }
    if rec.time.len() < 2 {
        return Err(fail("fewer than two samples were recorded".into()));
    }
    font().map_err(fail)?;
    let groups = panels(rec);
    let height = HEIGHT.max(200 * groups.len() as u32);
    let (t0, t1) = (rec.time[0], rec.time[rec.time.len() - 1]);
    let stride = rec.time.len().div_ceil(MAX_POINTS).max(1);
    let draw = || -> Result<(), Box<dyn std::error::Error>> {
        let root = BitMapBackend::new(path, (WIDTH, height)).into_drawing_area();
        root.fill(&WHITE)?;
        let areas = root.split_evenly((groups.len(), 1));
        let mut color = 0;
        for ((title, ylabel, cols), area) in groups.iter().zip(&areas) {
            let (lo, hi) = y_range(rec, cols);
            let mut chart = ChartBuilder::on(area)
                .caption(title, ("sans-serif", 20))
                .margin(10)
                .x_label_area_size(40)
                .y_label_area_size(80)
                .build_cartesian_2d(t0..t1, lo..hi)?;
            chart
                .configure_mesh()
                .x_desc("time [s]")
                .y_desc(ylabel.as_str())
                .label_style(("sans-serif", 14))
                .draw()?;
            for &j in cols {
                let style = COLORS[color % COLORS.len()].stroke_width(2);
                color += 1;
                let points = rec
                    .time
                    .iter()
                    .zip(&rec.columns[j])
                    .step_by(stride)
                    .filter(|(_, v)| v.is_finite())
                    .map(|(&t, &v)| (t, v));
                chart
                    .draw_series(LineSeries::new(points, style))?
                    .label(rec.signals[j].name.as_str())
                    .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], style));
            }
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .label_font(("sans-serif", 14))
                .draw()?;
        }
        root.present()?;
        Ok(())
    };
    draw().map_err(|e| fail(e.to_string()))
}

/// The median, quartiles and extremes of `values` (sorted in place; not empty).
pub(crate) fn spread(values: &mut [f64]) -> [f64; 5] {
    values.sort_by(f64::total_cmp);
    let q = |p: f64| {
        // Linear between the closest ranks (numpy's default).
        let h = p * (values.len() - 1) as f64;
        let (i, f) = (h.floor() as usize, h - h.floor());
        let next = values[(i + 1).min(values.len() - 1)];
        values[i] + f * (next - values[i])
    };
    [q(0.0), q(0.25), q(0.5), q(0.75), q(1.0)]
}

/// Width and height of the sweep plot, px.
pub const SPREAD_SIZE: (u32, u32) = (900, 600);

/// A PNG of a sweep metric against a parameter (`mrsim sweep plot`): at each x, every run as
/// a dot, the interquartile range as a bar, min to max as a thin line, and the medians
/// joined by a line. `groups` are (x, the runs' values), sorted by x.
pub fn plot_spread(
    path: &Path,
    title: &str,
    x_desc: &str,
    y_desc: &str,
    groups: &[(f64, Vec<f64>)],
) -> Result<(), PlotError> {
    let fail = |message: String| PlotError {
        path: path.to_path_buf(),
        message,
    };
    let finite: Vec<(f64, Vec<f64>)> = groups
        .iter()
        .map(|(x, v)| (*x, v.iter().copied().filter(|v| v.is_finite()).collect()))
        .filter(|(x, v): &(f64, Vec<f64>)| x.is_finite() && !v.is_empty())
        .collect();
    if finite.is_empty() {
        return Err(fail("no finite value to plot".into()));
    }
    font().map_err(fail)?;
    let root = BitMapBackend::new(path, SPREAD_SIZE).into_drawing_area();
    draw_spread(&root, title, x_desc, y_desc, &finite)
        .and_then(|()| root.present().map_err(|e| e.to_string()))
        .map_err(fail)
}

/// Draws [`plot_spread`]'s chart on `root`; `groups` sorted by x, finite, none empty.
fn draw_spread<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    title: &str,
    x_desc: &str,
    y_desc: &str,
    groups: &[(f64, Vec<f64>)],
) -> Result<(), String> {
    let (x0, x1) = (groups[0].0, groups[groups.len() - 1].0);
    let xpad = if x1 > x0 { (x1 - x0) * 0.08 } else { 1.0 };
    let all = groups.iter().flat_map(|(_, v)| v.iter().copied());
    let (lo, hi) = all.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    let ypad = if hi > lo { (hi - lo) * 0.08 } else { 1.0 };
    let stats: Vec<(f64, [f64; 5])> = groups
        .iter()
        .map(|(x, v)| (*x, spread(&mut v.clone())))
        .collect();
    // Bar half-width: an eighth of the spacing, so neighbours never touch.
    let half = if groups.len() > 1 {
        (x1 - x0) / (groups.len() - 1) as f64 * 0.12
    } else {
        0.1
    };
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(e)?;
    // Non-negative metrics (errors, times) start at 0 when the data are close to it.
    let y_from = if lo >= 0.0 {
        (lo - ypad).max(0.0)
    } else {
        lo - ypad
    };
    let mut chart = ChartBuilder::on(root)
        .caption(title, ("sans-serif", 20))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(90)
        // Headroom above the data for the legend, so it hides no run.
        .build_cartesian_2d((x0 - xpad)..(x1 + xpad), y_from..(hi + 4.0 * ypad))
        .map_err(e)?;
    chart
        .configure_mesh()
        .light_line_style(RGBColor(248, 248, 248))
        .x_desc(x_desc)
        .y_desc(y_desc)
        .label_style(("sans-serif", 14))
        .draw()
        .map_err(e)?;
    let (blue, grey) = (COLORS[0], COLORS[7]);
    chart
        .draw_series(
            stats
                .iter()
                .map(|(x, s)| PathElement::new([(*x, s[0]), (*x, s[4])], grey.stroke_width(1))),
        )
        .map_err(e)?
        .label("min to max")
        .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], grey.stroke_width(1)));
    chart
        .draw_series(stats.iter().map(|(x, s)| {
            Rectangle::new(
                [(*x - half, s[1]), (*x + half, s[3])],
                blue.mix(0.3).filled(),
            )
        }))
        .map_err(e)?
        .label("interquartile range")
        .legend(move |(x, y)| {
            Rectangle::new([(x, y - 5), (x + 20, y + 5)], blue.mix(0.3).filled())
        });
    chart
        .draw_series(groups.iter().flat_map(|(x, v)| {
            v.iter()
                .map(move |&y| Circle::new((*x + half * 1.6, y), 2, grey.filled()))
        }))
        .map_err(e)?
        .label("runs")
        .legend(move |(x, y)| Circle::new((x + 10, y), 2, grey.filled()));
    chart
        .draw_series(LineSeries::new(
            stats.iter().map(|(x, s)| (*x, s[2])),
            blue.stroke_width(2),
        ))
        .map_err(e)?
        .label("median")
        .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], blue.stroke_width(2)));
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .draw()
        .map_err(e)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::recorder::{Signal, Source};

    #[test]
    fn spread_is_min_quartiles_median_max() {
        assert_eq!(
            spread(&mut [4.0, 1.0, 3.0, 2.0, 5.0]),
            [1.0, 2.0, 3.0, 4.0, 5.0]
        );
        assert_eq!(spread(&mut [2.0, 1.0]), [1.0, 1.25, 1.5, 1.75, 2.0]);
        assert_eq!(spread(&mut [7.0]), [7.0; 5]);
    }

    #[test]
    fn the_spread_plot_has_a_bar_per_x_at_its_quartiles() {
        if font().is_err() {
            return; // writes_a_png_or_names_the_missing_font covers the error
        }
        let (w, h) = SPREAD_SIZE;
        let mut buf = vec![0u8; (w * h * 3) as usize];
        let groups: Vec<(f64, Vec<f64>)> = (1..=4)
            .map(|k| {
                (
                    k as f64,
                    (0..9).map(|i| k as f64 + 0.1 * i as f64).collect(),
                )
            })
            .collect();
        {
            let root = BitMapBackend::with_buffer(&mut buf, SPREAD_SIZE).into_drawing_area();
            draw_spread(&root, "t", "x", "y", &groups).unwrap();
            root.present().unwrap();
        }
        // The interquartile bars' fill: COLORS[0] at 30 % on white (188, 214, 232), or on a
        // grid line (170, 197, 215); not the median line itself (31, 119, 180).
        let fill = |x: u32, y: u32| {
            let i = ((y * w + x) * 3) as usize;
            let (r, b) = (buf[i] as i32, buf[i + 2] as i32);
            (160..=200).contains(&r) && b - r >= 35
        };
        // Per column, the top of a filled run of at least 20 px: a bar (about 40 px tall
        // here), not the legend's 11 px swatch.
        let bar_top = |x: u32| {
            let (mut run, mut top) = (0, 0);
            for y in 0..h {
                if fill(x, y) {
                    if run == 0 {
                        top = y;
                    }
                    run += 1;
                    if run >= 20 {
                        return Some(top);
                    }
                } else {
                    run = 0;
                }
            }
            None
        };
        let columns: Vec<Option<u32>> = (0..w).map(bar_top).collect();
        // Bars are clusters of such columns (grid lines and the median line cross them).
        let mut tops: Vec<u32> = Vec::new();
        let mut last = None;
        for (x, top) in columns.iter().enumerate() {
            let Some(top) = *top else { continue };
            match (last, tops.last_mut()) {
                (Some(l), Some(t)) if x - l <= 20 => *t = (*t).min(top),
                _ => tops.push(top),
            }
            last = Some(x);
        }
        assert_eq!(tops.len(), 4, "one bar per x: {tops:?}");
        // The quartiles rise with x (1.2-1.6, 2.2-2.6, ...): each bar's top is higher up.
        assert!(tops.windows(2).all(|t| t[1] < t[0]), "{tops:?}");
    }

    fn rec() -> MemoryRecorder {
        let sig = |name: &str, unit: Option<&str>| Signal {
            name: name.into(),
            component: 0,
            source: Source::Output(0),
            ty: VarType::Real,
            unit: unit.map(String::from),
        };
        let time: Vec<f64> = (0..500).map(|i| i as f64 / 100.0).collect();
        MemoryRecorder {
            signals: vec![
                sig("delta.theta[1]", Some("rad")),
                sig("delta.theta[2]", Some("rad")),
                sig("camera.valid", None),
            ],
            columns: vec![
                time.iter().map(|t| t.sin()).collect(),
                time.iter().map(|t| t.cos()).collect(),
                time.iter().map(|_| 1.0).collect(),
            ],
            strings: vec![],
            time,
            finished: true,
        }
    }

    #[test]
    fn groups_by_component_and_unit() {
        let p = panels(&rec());
        assert_eq!(p.len(), 2);
        assert_eq!(
            (p[0].0.as_str(), p[0].1.as_str()),
            ("delta [rad]", "value [rad]")
        );
        assert_eq!(p[0].2, vec![0, 1]);
        assert_eq!(y_range(&rec(), &[2]), (0.9, 1.1));
    }

    #[test]
    fn writes_a_png_or_names_the_missing_font() {
        let dir = std::env::temp_dir().join(format!("mrsim-plot-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("p.png");
        match plot(&path, &rec()) {
            Ok(()) => {
                let bytes = std::fs::read(&path).unwrap();
                assert_eq!(&bytes[1..4], b"PNG");
            }
            Err(e) => assert!(e.message.contains("font"), "{e}"),
        }
        let e = plot(&dir.join("none/p.png"), &rec()).unwrap_err();
        assert!(e.to_string().contains("none/p.png"), "{e}");
        let empty = MemoryRecorder::default();
        assert!(plot(&path, &empty).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

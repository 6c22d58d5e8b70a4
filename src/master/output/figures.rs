//! Figures: a small, experiment-independent plotting layer on `plotters`.
//!
//! It draws the three kinds of figure the paper needs, each written twice, as `STEM.png`
//! (bitmap) and `STEM.svg` (vector):
//! - [`line_figure`]: a grid of panels of time series (e.g. the 2x2 of Figure 6A-D), one
//!   legend per panel, solid, dashed or dotted lines in a colour-blind-friendly palette;
//! - [`bar_figure`]: grouped bars (Figure 7A's velocity quotients, a sensitivity chart);
//! - [`scatter_figure`]: labelled points with optional error bars (Figure 5A).
//!
//! Bad data never panics: NaN and infinite values are skipped (a line breaks at them; a
//! series with no finite point draws nothing but keeps its legend entry), flat data gets a
//! padded axis range, and empty inputs or inconsistent lengths are a [`FigureError`] that
//! names the file. As a last guard, a panic inside `plotters` is caught and reported as a
//! [`FigureError`] too.
//!
//! Font: plotters draws text only through a font back end; with none, all text silently
//! disappears. We use its pure-Rust `ab_glyph` back end with DejaVu Sans (Bitstream Vera
//! licence) embedded from the `dejavu` crate on crates.io, registered from bytes under the
//! family name `sans-serif`. That needs no fontconfig, freetype, pkg-config or installed
//! font at build or run time, and renders the same pixels on every machine. (plotters'
//! `ttf` back end would instead look fonts up through fontconfig and freetype: system `-dev`
//! packages at build time and installed fonts at run time, i.e. more moving parts.) The SVG
//! files name the family `sans-serif` and leave the glyphs to the viewer.

use std::ffi::OsString;
use std::fmt;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::FontStyle;

/// The font family name every text of the figures uses (registered by [`ensure_fonts`]).
const FAMILY: &str = "sans-serif";

/// Size of one panel of a [`line_figure`], in pixels (a 2x2 grid is 1200 x 900).
const PANEL: (u32, u32) = (600, 420);
/// Height of the band that holds a figure's title.
const TITLE_BAND: u32 = 60;

/// Most ticks plotters may put on a horizontal and a vertical axis.
const X_TICKS: usize = 8;
const Y_TICKS: usize = 10;

/// Font sizes in pixels.
const TITLE_SIZE: u32 = 30;
const CAPTION_SIZE: u32 = 23;
pub(super) const DESC_SIZE: u32 = 19;
pub(super) const TICK_SIZE: u32 = 16;
const LEGEND_SIZE: u32 = 16;
pub(super) const NOTE_SIZE: u32 = 14;

/// Tableau 10: distinguishable, and readable by most colour-blind readers.
const PALETTE: [RGBColor; 10] = [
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

/// The colour of a palette index; indices past the palette wrap around.
fn colour(index: usize) -> RGBColor {
    PALETTE[index % PALETTE.len()]
}

/// How a line is stroked.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Dash {
    /// A continuous line.
    #[default]
    Solid,
    /// Long dashes.
    Dashed,
    /// Short dashes, almost dots.
    Dotted,
}

/// The look of a [`Series`]: a colour from the figure palette and a dash pattern.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Style {
    /// Index into the palette (Tableau 10; wraps around past 10).
    pub colour: usize,
    /// Solid, dashed or dotted.
    pub dash: Dash,
}

impl Style {
    /// A solid line in palette colour `colour`.
    pub fn solid(colour: usize) -> Self {
        Self {
            colour,
            dash: Dash::Solid,
        }
    }

    /// A dashed line in palette colour `colour`.
    pub fn dashed(colour: usize) -> Self {
        Self {
            colour,
            dash: Dash::Dashed,
        }
    }

    /// A dotted line in palette colour `colour`.
    pub fn dotted(colour: usize) -> Self {
        Self {
            colour,
            dash: Dash::Dotted,
        }
    }
}

/// One line of a [`Panel`]: `y` against `x`, point by point.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Series {
    /// The legend entry.
    pub label: String,
    /// Abscissae; must have the length of `y`.
    pub x: Vec<f64>,
    /// Ordinates; a non-finite value (or abscissa) breaks the line there.
    pub y: Vec<f64>,
    /// Colour and dash pattern.
    pub style: Style,
}

impl Series {
    /// A series from its label, data and style.
    pub fn new(label: impl Into<String>, x: Vec<f64>, y: Vec<f64>, style: Style) -> Self {
        Self {
            label: label.into(),
            x,
            y,
            style,
        }
    }
}

/// One panel of a [`line_figure`]: axes, their labels, and the series drawn in them.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Panel {
    /// Shown above the panel (e.g. "A  elbow angle").
    pub title: String,
    /// Label of the horizontal axis, with its unit.
    pub x_label: String,
    /// Label of the vertical axis, with its unit.
    pub y_label: String,
    /// The lines, drawn in order; each one gets a legend entry.
    pub series: Vec<Series>,
}

/// One bar of a [`bar_figure`].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Bar {
    /// The group on the horizontal axis this bar stands in (groups keep their first order).
    pub group: String,
    /// The legend entry; bars with the same label share a colour across groups.
    pub label: String,
    /// The bar's height; a non-finite value draws no bar.
    pub value: f64,
}

/// One labelled point of a [`scatter_figure`].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Point {
    /// Written next to the point.
    pub label: String,
    /// Abscissa.
    pub x: f64,
    /// Ordinate.
    pub y: f64,
    /// Half-width of a horizontal error bar, if any.
    pub x_err: Option<f64>,
    /// Half-height of a vertical error bar, if any.
    pub y_err: Option<f64>,
}

/// Why a figure could not be drawn.
#[derive(Debug, Clone, PartialEq)]
pub enum FigureErrorKind {
    /// There is nothing to draw (no panel, no series, no bar, no point); names what.
    Empty(String),
    /// The input is inconsistent (mismatched lengths, zero columns, ...); says how.
    Invalid(String),
    /// The embedded font could not be registered with plotters.
    Font,
    /// plotters failed to lay out, draw or write the file; its message.
    Draw(String),
}

impl fmt::Display for FigureErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Empty(what) => write!(f, "nothing to draw: {what}"),
            Self::Invalid(why) => write!(f, "invalid input: {why}"),
            Self::Font => write!(f, "the embedded DejaVu Sans font could not be registered"),
            Self::Draw(cause) => write!(f, "drawing failed: {cause}"),
        }
    }
}

/// A figure that could not be drawn: the file it was for and the cause.
#[derive(Debug, Clone, PartialEq)]
pub struct FigureError {
    /// The file being written (for input errors, the figure's `.png`).
    pub path: PathBuf,
    /// What went wrong.
    pub kind: FigureErrorKind,
}

impl fmt::Display for FigureError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "figure {}: {}", self.path.display(), self.kind)
    }
}

impl std::error::Error for FigureError {}

/// Register DejaVu Sans (regular and bold) as `sans-serif`, once per process.
fn ensure_fonts() -> bool {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    *REGISTERED.get_or_init(|| {
        plotters::style::register_font(FAMILY, FontStyle::Normal, dejavu::sans::regular()).is_ok()
            && plotters::style::register_font(FAMILY, FontStyle::Bold, dejavu::sans::bold()).is_ok()
    })
}

/// `stem` with `.ext` appended (not substituted: a stem may hold dots, like `fig6.a`).
pub(super) fn with_suffix(stem: &Path, ext: &str) -> PathBuf {
    let mut name = OsString::from(stem.as_os_str());
    name.push(".");
    name.push(ext);
    PathBuf::from(name)
}

/// Draw one figure with `png` into `stem.png` and with `svg` into `stem.svg`, both
/// `size` pixels; any error or panic becomes a [`FigureError`] naming the file.
pub(super) fn render<P, S>(stem: &Path, size: (u32, u32), png: P, svg: S) -> Result<(), FigureError>
where
    P: FnOnce(&DrawingArea<BitMapBackend<'_>, Shift>) -> Result<(), String>,
    S: FnOnce(&DrawingArea<SVGBackend<'_>, Shift>) -> Result<(), String>,
{
    let png_path = with_suffix(stem, "png");
    if !ensure_fonts() {
        return Err(FigureError {
            path: png_path,
            kind: FigureErrorKind::Font,
        });
    }
    let svg_path = with_suffix(stem, "svg");
    guarded(&png_path, || {
        let root = BitMapBackend::new(&png_path, size).into_drawing_area();
        png(&root)?;
        root.present().map_err(|e| e.to_string())
    })?;
    guarded(&svg_path, || {
        let root = SVGBackend::new(&svg_path, size).into_drawing_area();
        svg(&root)?;
        root.present().map_err(|e| e.to_string())
    })
}

/// Run `draw`, turning its error or a panic inside plotters into a [`FigureError`].
fn guarded(path: &Path, draw: impl FnOnce() -> Result<(), String>) -> Result<(), FigureError> {
    let cause = match catch_unwind(AssertUnwindSafe(draw)) {
        Ok(Ok(())) => return Ok(()),
        Ok(Err(cause)) => cause,
        Err(payload) => {
            let message = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".to_string());
            format!("plotters panicked: {message}")
        }
    };
    Err(FigureError {
        path: path.to_path_buf(),
        kind: FigureErrorKind::Draw(cause),
    })
}

/// Render any displayable plotters error as text.
pub(super) fn text<E: fmt::Display>(e: E) -> String {
    e.to_string()
}

/// The font of a given size in the figure family.
pub(super) fn font(size: u32) -> TextStyle<'static> {
    (FAMILY, size).into_font().into()
}

/// Running minimum and maximum of the finite values seen.
#[derive(Debug, Clone, Copy)]
struct Extent {
    lo: f64,
    hi: f64,
}

impl Extent {
    fn new() -> Self {
        Self {
            lo: f64::INFINITY,
            hi: f64::NEG_INFINITY,
        }
    }

    fn add(&mut self, v: f64) {
        if v.is_finite() {
            self.lo = self.lo.min(v);
            self.hi = self.hi.max(v);
        }
    }

    /// The axis range: the extent padded by 5 % each side; a flat extent is padded by
    /// 10 % of its value (or 0.5 at zero); no data gives 0..1. Always finite with a finite,
    /// positive width: plotters' tick search never ends on an infinite width, so the
    /// extent is first clamped to +-1e300 (larger values are drawn off the axes).
    fn range(self) -> std::ops::Range<f64> {
        if self.lo > self.hi {
            return 0.0..1.0;
        }
        let (lo, hi) = (self.lo.max(-LIMIT), self.hi.min(LIMIT));
        let span = hi - lo;
        let scale = lo.abs().max(hi.abs());
        let pad = if span > scale * 1e-9 && span > TINY {
            span * 0.05
        } else if scale > TINY {
            scale * 0.1
        } else {
            0.5
        };
        (lo - pad)..(hi + pad)
    }
}

/// Largest magnitude an axis range reaches.
const LIMIT: f64 = 1e300;
/// Smallest axis width worth resolving; below it, a range counts as flat.
const TINY: f64 = 1e-200;

/// Split a series into its runs of consecutive finite points; a line breaks between runs.
fn finite_runs(x: &[f64], y: &[f64]) -> Vec<Vec<(f64, f64)>> {
    let mut runs = Vec::new();
    let mut run = Vec::new();
    for (&a, &b) in x.iter().zip(y) {
        if a.is_finite() && b.is_finite() {
            run.push((a, b));
        } else if !run.is_empty() {
            runs.push(std::mem::take(&mut run));
        }
    }
    if !run.is_empty() {
        runs.push(run);
    }
    runs
}

/// How the tick labels of one axis are written: the fewest digits that still show every
/// tick plotters will place exactly, in scientific notation for very large or small
/// magnitudes, and never as "-0".
struct Ticks {
    scientific: bool,
    digits: usize,
}

impl Ticks {
    fn new(range: &std::ops::Range<f64>, count: usize) -> Self {
        let ticks = RangedCoordf64::from(range.clone()).key_points(count);
        let magnitude = range.start.abs().max(range.end.abs());
        let scientific = !(1e-4..1e6).contains(&magnitude);
        let step = match ticks.as_slice() {
            [a, b, ..] => (b - a).abs(),
            _ => range.end - range.start,
        };
        let digits = (0..12)
            .find(|&digits| {
                let t = Self { scientific, digits };
                ticks.iter().all(|&v| {
                    t.format(v)
                        .parse::<f64>()
                        .is_ok_and(|back| (back - v).abs() <= step * 1e-6)
                })
            })
            .unwrap_or(12);
        Self { scientific, digits }
    }

    fn format(&self, v: f64) -> String {
        let d = self.digits;
        let s = if self.scientific && v == 0.0 {
            "0".to_string()
        } else if self.scientific {
            format!("{v:.d$e}")
        } else {
            format!("{v:.d$}")
        };
        match s.strip_prefix('-') {
            Some(rest) if s.parse::<f64>() == Ok(0.0) => rest.to_string(),
            _ => s,
        }
    }
}

/// The corner of a panel that the fewest data points fall into, for its legend.
fn quiet_corner(
    panel: &Panel,
    x: &std::ops::Range<f64>,
    y: &std::ops::Range<f64>,
) -> SeriesLabelPosition {
    // Counts for upper right, upper left, lower right, lower left, in order of preference.
    let mut counts = [0usize; 4];
    let (w, h) = (x.end - x.start, y.end - y.start);
    for s in &panel.series {
        for (&a, &b) in s.x.iter().zip(&s.y) {
            if !(a.is_finite() && b.is_finite()) {
                continue;
            }
            let (u, v) = ((a - x.start) / w, (b - y.start) / h);
            let right = u > 0.55;
            let left = u < 0.45;
            let upper = v > 0.6;
            let lower = v < 0.4;
            counts[0] += usize::from(right && upper);
            counts[1] += usize::from(left && upper);
            counts[2] += usize::from(right && lower);
            counts[3] += usize::from(left && lower);
        }
    }
    let best = (0..4).min_by_key(|&i| counts[i]).unwrap_or(0);
    match best {
        1 => SeriesLabelPosition::UpperLeft,
        2 => SeriesLabelPosition::LowerRight,
        3 => SeriesLabelPosition::LowerLeft,
        _ => SeriesLabelPosition::UpperRight,
    }
}

/// Draw a grid of line panels into `stem.png` and `stem.svg`.
///
/// `panels` fill a grid of `columns` columns row by row (`ceil(len / columns)` rows); each
/// panel is 600 x 420 pixels below a 60-pixel title band, so a 2x2 grid is 1200 x 900. Each
/// panel has its own legend with every series of it, in the corner with the least data.
///
/// Errors: no panel, a panel with no series, `columns == 0`, or a series whose `x` and `y`
/// lengths differ; or the files cannot be written.
pub fn line_figure(
    stem: &Path,
    title: &str,
    panels: &[Panel],
    columns: usize,
) -> Result<(), FigureError> {
    let input = |kind| FigureError {
        path: with_suffix(stem, "png"),
        kind,
    };
    if panels.is_empty() {
        return Err(input(FigureErrorKind::Empty("no panels".into())));
    }
    if columns == 0 {
        return Err(input(FigureErrorKind::Invalid("zero columns".into())));
    }
    for p in panels {
        if p.series.is_empty() {
            return Err(input(FigureErrorKind::Empty(format!(
                "panel '{}' has no series",
                p.title
            ))));
        }
        for s in &p.series {
            if s.x.len() != s.y.len() {
                return Err(input(FigureErrorKind::Invalid(format!(
                    "series '{}' of panel '{}' has {} x but {} y values",
                    s.label,
                    p.title,
                    s.x.len(),
                    s.y.len()
                ))));
            }
        }
    }
    let columns = columns.min(panels.len());
    let rows = panels.len().div_ceil(columns);
    let size = (PANEL.0 * columns as u32, TITLE_BAND + PANEL.1 * rows as u32);
    render(
        stem,
        size,
        |root| draw_lines(root, title, panels, rows, columns),
        |root| draw_lines(root, title, panels, rows, columns),
    )
}

fn draw_lines<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    panels: &[Panel],
    rows: usize,
    columns: usize,
) -> Result<(), String> {
    root.fill(&WHITE).map_err(text)?;
    let body = titled(root, title)?;
    let areas = body.split_evenly((rows, columns));
    for (panel, area) in panels.iter().zip(&areas) {
        draw_panel(area, panel)?;
    }
    Ok(())
}

/// Draw the figure title in the top band; returns the area below it.
pub(super) fn titled<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
) -> Result<DrawingArea<DB, Shift>, String> {
    let (top, body) = root.split_vertically(TITLE_BAND);
    let (w, h) = top.dim_in_pixel();
    let style = (FAMILY, TITLE_SIZE, FontStyle::Bold)
        .into_font()
        .color(&BLACK)
        .pos(Pos::new(HPos::Center, VPos::Center));
    top.draw(&Text::new(
        title.to_string(),
        (w as i32 / 2, h as i32 / 2),
        style,
    ))
    .map_err(text)?;
    Ok(body)
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
) -> Result<(), String> {
    let (mut xe, mut ye) = (Extent::new(), Extent::new());
    for s in &panel.series {
        for (&a, &b) in s.x.iter().zip(&s.y) {
            if a.is_finite() && b.is_finite() {
                xe.add(a);
                ye.add(b);
            }
        }
    }
    let (xr, yr) = (xe.range(), ye.range());
    let corner = quiet_corner(panel, &xr, &yr);
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, font(CAPTION_SIZE))
        .margin(12)
        .x_label_area_size(48)
        .y_label_area_size(84)
        .build_cartesian_2d(xr.clone(), yr.clone())
        .map_err(text)?;
    let (xt, yt) = (Ticks::new(&xr, X_TICKS), Ticks::new(&yr, Y_TICKS));
    chart
        .configure_mesh()
        .x_label_formatter(&|v| xt.format(*v))
        .y_label_formatter(&|v| yt.format(*v))
        .x_desc(&panel.x_label)
        .y_desc(&panel.y_label)
        .axis_desc_style(font(DESC_SIZE))
        .label_style(font(TICK_SIZE))
        .x_labels(X_TICKS)
        .y_labels(Y_TICKS)
        .bold_line_style(RGBColor(225, 225, 225))
        .light_line_style(TRANSPARENT)
        .axis_style(BLACK)
        .draw()
        .map_err(text)?;
    for s in &panel.series {
        let c = colour(s.style.colour);
        let line = c.stroke_width(2);
        let runs = finite_runs(&s.x, &s.y);
        // One legend entry per series, attached to its first run (an empty one if none).
        let first = runs.first().cloned().unwrap_or_default();
        let annotation = draw_run(&mut chart, first, s.style.dash, line)?;
        let dash = s.style.dash;
        annotation
            .label(s.label.as_str())
            .legend(move |(x, y)| legend_line(x, y, dash, line));
        for run in runs.into_iter().skip(1) {
            draw_run(&mut chart, run, s.style.dash, line)?;
        }
    }
    chart
        .configure_series_labels()
        .position(corner)
        .label_font(font(LEGEND_SIZE))
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(160, 160, 160))
        .margin(8)
        .draw()
        .map_err(text)?;
    Ok(())
}

type Chart<'a, DB> = ChartContext<
    'a,
    DB,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// Draw one finite run of a series with its dash pattern; returns its legend annotation.
fn draw_run<'c, 'a, DB: DrawingBackend + 'a>(
    chart: &'c mut Chart<'a, DB>,
    run: Vec<(f64, f64)>,
    dash: Dash,
    line: ShapeStyle,
) -> Result<SeriesAnno<'c, 'a, DB>, String> {
    match dash {
        Dash::Solid => chart.draw_series(LineSeries::new(run, line)),
        Dash::Dashed => chart.draw_series(DashedLineSeries::new(run, 10, 6, line)),
        Dash::Dotted => chart.draw_series(DashedLineSeries::new(run, 3, 4, line)),
    }
    .map_err(text)
}

type SeriesAnno<'c, 'a, DB> = &'c mut plotters::chart::SeriesAnno<'a, DB>;

/// The legend sample of a line: 24 pixels with the series' dash pattern.
fn legend_line(
    x: i32,
    y: i32,
    dash: Dash,
    line: ShapeStyle,
) -> DashedPathElement<std::vec::IntoIter<(i32, i32)>, i32> {
    let (on, off) = match dash {
        Dash::Solid => (100, 1),
        Dash::Dashed => (8, 4),
        Dash::Dotted => (3, 4),
    };
    DashedPathElement::new(vec![(x, y), (x + 24, y)], on, off, line)
}

/// Draw grouped bars into `stem.png` and `stem.svg`.
///
/// Groups stand along the horizontal axis in the order they first appear; within a group,
/// bars are placed by label, labels ordered by first appearance; one legend entry and one
/// colour per label. Each bar carries its value; a non-finite value draws no bar. The value
/// axis always includes zero, drawn as a black line.
///
/// Errors: no bar; or the files cannot be written.
pub fn bar_figure(
    stem: &Path,
    title: &str,
    y_label: &str,
    bars: &[Bar],
) -> Result<(), FigureError> {
    if bars.is_empty() {
        return Err(FigureError {
            path: with_suffix(stem, "png"),
            kind: FigureErrorKind::Empty("no bars".into()),
        });
    }
    let mut groups: Vec<&str> = Vec::new();
    let mut labels: Vec<&str> = Vec::new();
    for b in bars {
        if !groups.contains(&b.group.as_str()) {
            groups.push(&b.group);
        }
        if !labels.contains(&b.label.as_str()) {
            labels.push(&b.label);
        }
    }
    let width = (220 + 70 * groups.len() * labels.len()).clamp(800, 1800) as u32;
    let size = (width, 650);
    render(
        stem,
        size,
        |root| draw_bars(root, title, y_label, bars, &groups, &labels),
        |root| draw_bars(root, title, y_label, bars, &groups, &labels),
    )
}

fn draw_bars<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    y_label: &str,
    bars: &[Bar],
    groups: &[&str],
    labels: &[&str],
) -> Result<(), String> {
    root.fill(&WHITE).map_err(text)?;
    let body = titled(root, title)?;
    let mut ye = Extent::new();
    ye.add(0.0);
    for b in bars {
        ye.add(b.value);
    }
    // Bars start from the axis when all values share a sign, rather than from the padding;
    // above the data, headroom for the values and the legend (about 22 px per entry).
    let padded = ye.range();
    let lo = if ye.lo >= 0.0 { 0.0 } else { padded.start };
    let top = ye.hi.clamp(0.0, LIMIT);
    let headroom = ((labels.len() as f64 * 22.0 + 40.0) / 480.0).min(0.8);
    let hi = top + (top - lo) * headroom;
    let yr = if hi > lo { lo..hi } else { padded };
    let n = groups.len();
    let xr = -0.5..n as f64 - 0.5;
    let mut chart = ChartBuilder::on(&body)
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(80)
        .build_cartesian_2d(xr, yr.clone())
        .map_err(text)?;
    let yt = Ticks::new(&yr, Y_TICKS);
    chart
        .configure_mesh()
        .disable_x_mesh()
        .x_labels(0)
        .y_desc(y_label)
        .axis_desc_style(font(DESC_SIZE))
        .label_style(font(TICK_SIZE))
        .y_labels(Y_TICKS)
        .y_label_formatter(&|v| yt.format(*v))
        .bold_line_style(RGBColor(225, 225, 225))
        .light_line_style(TRANSPARENT)
        .axis_style(BLACK)
        .draw()
        .map_err(text)?;
    // Group names under the axis, centred on their groups (plotters' ticks would not be).
    let group_style = font(DESC_SIZE).pos(Pos::new(HPos::Center, VPos::Top));
    for (i, g) in groups.iter().enumerate() {
        let (px, py) = chart.backend_coord(&(i as f64, chart.y_range().start));
        root.draw(&Text::new(
            g.to_string(),
            (px, py + 10),
            group_style.clone(),
        ))
        .map_err(text)?;
    }
    let slot = 0.8 / labels.len() as f64;
    let show_values = bars.len() <= 40;
    let values = ValueFormat::new(bars);
    for (j, &label) in labels.iter().enumerate() {
        let c = colour(j);
        let mut rects = Vec::new();
        let mut notes = Vec::new();
        for b in bars
            .iter()
            .filter(|b| b.label == label && b.value.is_finite())
        {
            let g = groups.iter().position(|&g| g == b.group).unwrap_or(0) as f64;
            let x0 = g - 0.4 + j as f64 * slot;
            let (x0, x1) = (x0 + slot * 0.06, x0 + slot * 0.94);
            rects.push(Rectangle::new([(x0, 0.0), (x1, b.value)], c.filled()));
            if show_values {
                let v = if b.value >= 0.0 {
                    VPos::Bottom
                } else {
                    VPos::Top
                };
                let style = font(NOTE_SIZE).pos(Pos::new(HPos::Center, v));
                let dy = if b.value >= 0.0 { -3 } else { 3 };
                notes.push(
                    EmptyElement::at(((x0 + x1) / 2.0, b.value))
                        + Text::new(values.format(b.value), (0, dy), style),
                );
            }
        }
        chart
            .draw_series(rects)
            .map_err(text)?
            .label(label)
            .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 14, y + 6)], c.filled()));
        chart.draw_series(notes).map_err(text)?;
    }
    chart
        .draw_series(std::iter::once(PathElement::new(
            vec![(-0.5, 0.0), (n as f64 - 0.5, 0.0)],
            BLACK.stroke_width(1),
        )))
        .map_err(text)?;
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font(font(LEGEND_SIZE))
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(160, 160, 160))
        .margin(8)
        .draw()
        .map_err(text)?;
    Ok(())
}

/// How the values on top of the bars are written: one format for all, three significant
/// digits of the largest, in scientific notation for very large or small ones.
struct ValueFormat {
    scientific: bool,
    digits: usize,
}

impl ValueFormat {
    fn new(bars: &[Bar]) -> Self {
        let largest = bars
            .iter()
            .map(|b| b.value.abs())
            .filter(|v| v.is_finite())
            .fold(0.0, f64::max);
        if largest == 0.0 {
            return Self {
                scientific: false,
                digits: 0,
            };
        }
        if !(1e-2..1e4).contains(&largest) {
            return Self {
                scientific: true,
                digits: 2,
            };
        }
        let digits = (2 - largest.log10().floor() as i32).clamp(0, 4) as usize;
        Self {
            scientific: false,
            digits,
        }
    }

    fn format(&self, v: f64) -> String {
        let d = self.digits;
        if self.scientific {
            format!("{v:.d$e}")
        } else {
            format!("{v:.d$}")
        }
    }
}

/// Draw labelled points, with optional error bars, into `stem.png` and `stem.svg`.
///
/// Each point has its own palette colour and its label written beside it; `x_err` and
/// `y_err` draw capped error bars of that half-width (absolute value; non-finite ones are
/// left out). Where zero lies inside an axis range, a dashed grey reference line marks it.
/// Points with a non-finite coordinate are skipped.
///
/// Errors: no point; or the files cannot be written.
pub fn scatter_figure(
    stem: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    points: &[Point],
) -> Result<(), FigureError> {
    if points.is_empty() {
        return Err(FigureError {
            path: with_suffix(stem, "png"),
            kind: FigureErrorKind::Empty("no points".into()),
        });
    }
    render(
        stem,
        (900, 720),
        |root| draw_scatter(root, title, x_label, y_label, points),
        |root| draw_scatter(root, title, x_label, y_label, points),
    )
}

/// An error half-width if it is usable.
fn error_bar(e: Option<f64>) -> Option<f64> {
    e.map(f64::abs).filter(|e| e.is_finite() && *e > 0.0)
}

fn draw_scatter<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    x_label: &str,
    y_label: &str,
    points: &[Point],
) -> Result<(), String> {
    root.fill(&WHITE).map_err(text)?;
    let body = titled(root, title)?;
    let finite: Vec<&Point> = points
        .iter()
        .filter(|p| p.x.is_finite() && p.y.is_finite())
        .collect();
    let (mut xe, mut ye) = (Extent::new(), Extent::new());
    for p in &finite {
        let (ex, ey) = (
            error_bar(p.x_err).unwrap_or(0.0),
            error_bar(p.y_err).unwrap_or(0.0),
        );
        xe.add(p.x - ex);
        xe.add(p.x + ex);
        ye.add(p.y - ey);
        ye.add(p.y + ey);
    }
    // Extra room on the right for the labels written beside the points.
    let xr = xe.range();
    let xr = xr.start..xr.end + (xr.end - xr.start) * 0.08;
    let yr = ye.range();
    let mut chart = ChartBuilder::on(&body)
        .margin(16)
        .x_label_area_size(52)
        .y_label_area_size(80)
        .build_cartesian_2d(xr.clone(), yr.clone())
        .map_err(text)?;
    let (xt, yt) = (Ticks::new(&xr, X_TICKS), Ticks::new(&yr, Y_TICKS));
    chart
        .configure_mesh()
        .x_label_formatter(&|v| xt.format(*v))
        .y_label_formatter(&|v| yt.format(*v))
        .x_desc(x_label)
        .y_desc(y_label)
        .axis_desc_style(font(DESC_SIZE))
        .label_style(font(TICK_SIZE))
        .x_labels(X_TICKS)
        .y_labels(Y_TICKS)
        .bold_line_style(RGBColor(225, 225, 225))
        .light_line_style(TRANSPARENT)
        .axis_style(BLACK)
        .draw()
        .map_err(text)?;
    let grey = RGBColor(120, 120, 120).stroke_width(1);
    if xr.start < 0.0 && xr.end > 0.0 {
        chart
            .draw_series(DashedLineSeries::new(
                vec![(0.0, yr.start), (0.0, yr.end)],
                6,
                5,
                grey,
            ))
            .map_err(text)?;
    }
    if yr.start < 0.0 && yr.end > 0.0 {
        chart
            .draw_series(DashedLineSeries::new(
                vec![(xr.start, 0.0), (xr.end, 0.0)],
                6,
                5,
                grey,
            ))
            .map_err(text)?;
    }
    for (i, p) in points.iter().enumerate() {
        if !(p.x.is_finite() && p.y.is_finite()) {
            continue;
        }
        let c = colour(i);
        let whisker = c.stroke_width(2);
        // Whiskers in data coordinates, caps of fixed pixel size at their ends.
        let mut whiskers = Vec::new();
        let mut caps = Vec::new();
        if let Some(e) = error_bar(p.x_err) {
            whiskers.push(PathElement::new(
                vec![(p.x - e, p.y), (p.x + e, p.y)],
                whisker,
            ));
            for end in [p.x - e, p.x + e] {
                let cap = PathElement::new(vec![(0, -5), (0, 5)], whisker);
                caps.push(EmptyElement::at((end, p.y)) + cap);
            }
        }
        if let Some(e) = error_bar(p.y_err) {
            whiskers.push(PathElement::new(
                vec![(p.x, p.y - e), (p.x, p.y + e)],
                whisker,
            ));
            for end in [p.y - e, p.y + e] {
                let cap = PathElement::new(vec![(-5, 0), (5, 0)], whisker);
                caps.push(EmptyElement::at((p.x, end)) + cap);
            }
        }
        chart.draw_series(whiskers).map_err(text)?;
        chart.draw_series(caps).map_err(text)?;
        let marker = EmptyElement::at((p.x, p.y))
            + Circle::new((0, 0), 6, c.filled())
            + Circle::new((0, 0), 6, BLACK.stroke_width(1))
            + Text::new(
                p.label.clone(),
                (9, -9),
                font(LEGEND_SIZE).pos(Pos::new(HPos::Left, VPos::Bottom)),
            );
        chart.draw_series(std::iter::once(marker)).map_err(text)?;
    }
    Ok(())
}

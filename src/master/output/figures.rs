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
//! files name the family `sans-serif` and leave the glyphs to the viewer. The PNGs' text is
//! drawn glyph by glyph by [`super::glyphs`] (plotters' own path spaces letters unevenly).

use super::glyphs::EvenText;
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
    /// Shaded intervals of the horizontal axis (e.g. a perturbation pulse), drawn under
    /// the lines; each one gets a legend entry after those of the series.
    pub bands: Vec<Band>,
}

/// A shaded interval `from..to` of a [`Panel`]'s horizontal axis, over its full height.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Band {
    /// The legend entry (e.g. "pulse").
    pub label: String,
    /// Start of the interval; a non-finite bound draws no band (the legend entry stays).
    pub from: f64,
    /// End of the interval.
    pub to: f64,
    /// Index into the palette; the band is a light tint of that colour.
    pub colour: usize,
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
    P: FnOnce(&DrawingArea<EvenText<'_>, Shift>) -> Result<(), String>,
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
        let root = EvenText(BitMapBackend::new(&png_path, size)).into_drawing_area();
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
pub(super) struct Ticks {
    scientific: bool,
    digits: usize,
}

impl Ticks {
    pub(super) fn new(range: &std::ops::Range<f64>, count: usize) -> Self {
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

    pub(super) fn format(&self, v: f64) -> String {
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

/// The styles the series of one panel are drawn with: `styles` in order, except that a
/// style whose colour and dash an earlier series already has is replaced, so that no two
/// series of a panel look alike. The replacement keeps the dash and takes the next palette
/// colour no series of the panel uses; failing that, the first free colour and dash pair;
/// (with more than 30 series, duplicates are left as they are).
pub fn distinct_styles(styles: &[Style]) -> Vec<Style> {
    let key = |s: &Style| (s.colour % PALETTE.len(), s.dash);
    let mut out: Vec<Style> = Vec::with_capacity(styles.len());
    for (i, &s) in styles.iter().enumerate() {
        let taken = |t: &Style| out.iter().any(|u| key(u) == key(t));
        if !taken(&s) {
            out.push(s);
            continue;
        }
        // Colours of the panel's other series, not only those already placed.
        let used = |c: usize| {
            styles
                .iter()
                .enumerate()
                .any(|(j, u)| j != i && u.colour % PALETTE.len() == c % PALETTE.len())
                || out
                    .iter()
                    .any(|u| u.colour % PALETTE.len() == c % PALETTE.len())
        };
        let unused_colour = (1..PALETTE.len())
            .map(|k| Style {
                colour: (s.colour + k) % PALETTE.len(),
                dash: s.dash,
            })
            .find(|t| !used(t.colour));
        let any_free = || {
            [s.dash, Dash::Solid, Dash::Dashed, Dash::Dotted]
                .into_iter()
                .flat_map(|dash| (0..PALETTE.len()).map(move |colour| Style { colour, dash }))
                .find(|t| !taken(t))
        };
        out.push(unused_colour.or_else(any_free).unwrap_or(s));
    }
    out
}

/// Margin kept free on each side of a figure title.
const TITLE_MARGIN: u32 = 16;
/// Smallest title size on one line, and the sizes a title wrapped on two lines may take.
const TITLE_MIN_SIZE: u32 = 24;
const TITLE_WRAPPED_SIZES: std::ops::RangeInclusive<u32> = 12..=24;

/// How a figure title is set: its font size and its lines (one, or two when one line
/// would not fit at a readable size).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TitleLayout {
    /// Font size in pixels.
    pub size: u32,
    /// The lines, top to bottom.
    pub lines: Vec<String>,
}

impl TitleLayout {
    /// The width in pixels of the widest line.
    pub fn width(&self) -> u32 {
        self.lines
            .iter()
            .map(|l| title_width(l, self.size))
            .max()
            .unwrap_or(0)
    }
}

fn title_font(size: u32) -> TextStyle<'static> {
    (FAMILY, size, FontStyle::Bold).into_font().color(&BLACK)
}

/// The width of `text` in the bold title font of `size` (0 if the font is unavailable).
fn title_width(text: &str, size: u32) -> u32 {
    ensure_fonts();
    title_font(size).font.box_size(text).map_or(0, |b| b.0)
}

/// The width of `text` in the regular font of `size` (0 if the font is unavailable).
fn text_width(text: &str, size: u32) -> u32 {
    ensure_fonts();
    font(size).font.box_size(text).map_or(0, |b| b.0)
}

/// Sets `title` for a canvas `width` pixels wide, keeping [`TITLE_MARGIN`] free each side:
/// one line at the largest size from 30 down to 24 px that fits; else two lines, broken at
/// the space that balances them best, at the largest size from 24 down to 12 px that fits;
/// else those two lines at 12 px.
pub fn title_layout(title: &str, width: u32) -> TitleLayout {
    let room = width.saturating_sub(2 * TITLE_MARGIN);
    for size in (TITLE_MIN_SIZE..=TITLE_SIZE).rev() {
        if title_width(title, size) <= room {
            return TitleLayout {
                size,
                lines: vec![title.to_string()],
            };
        }
    }
    let words: Vec<&str> = title.split(' ').collect();
    let split = |size: u32| {
        (1..words.len())
            .map(|k| vec![words[..k].join(" "), words[k..].join(" ")])
            .min_by_key(|lines| {
                lines
                    .iter()
                    .map(|l| title_width(l, size))
                    .max()
                    .unwrap_or(0)
            })
    };
    let Some(_) = split(TITLE_MIN_SIZE) else {
        // One word: shrink it until it fits.
        let size = (TITLE_WRAPPED_SIZES.rev())
            .find(|&s| title_width(title, s) <= room)
            .unwrap_or(*TITLE_WRAPPED_SIZES.start());
        return TitleLayout {
            size,
            lines: vec![title.to_string()],
        };
    };
    let mut last = None;
    for size in TITLE_WRAPPED_SIZES.rev() {
        let lines = split(size).unwrap_or_default();
        let layout = TitleLayout { size, lines };
        if layout.width() <= room {
            return layout;
        }
        last = Some(layout);
    }
    last.unwrap_or(TitleLayout {
        size: *TITLE_WRAPPED_SIZES.start(),
        lines: vec![title.to_string()],
    })
}

/// Legend geometry, in pixels: inner padding, row height, line sample length, gap between
/// sample and text, gap between columns, and distance from the plot's edges.
const LEGEND_PAD: u32 = 8;
const LEGEND_ROW: u32 = 22;
const LEGEND_SAMPLE: u32 = 24;
const LEGEND_GAP: u32 = 8;
const LEGEND_COLUMN_GAP: u32 = 16;
const LEGEND_OFFSET: i32 = 8;
/// Largest share of the plot's height that headroom for a legend may take.
const LEGEND_MAX_HEADROOM: f64 = 0.6;

/// Where a panel's legend goes: its box in the pixels of the plotting area (origin at the
/// top left), its number of columns, and the vertical axis range the panel is drawn with
/// (the data range, or that range extended upwards to make room for the legend above the data).
#[derive(Debug, Clone, PartialEq)]
pub struct LegendPlacement {
    /// Left edge of the box.
    pub x: i32,
    /// Top edge of the box.
    pub y: i32,
    /// Width of the box.
    pub width: u32,
    /// Height of the box.
    pub height: u32,
    /// Entries are laid out row by row in this many columns.
    pub columns: usize,
    /// The vertical axis range to draw the panel with.
    pub y_range: std::ops::Range<f64>,
}

impl LegendPlacement {
    /// Whether the point `(px, py)` (plot pixels) lies in the box grown by `grow` pixels.
    pub fn covers(&self, px: f64, py: f64, grow: f64) -> bool {
        px >= self.x as f64 - grow
            && px <= (self.x + self.width as i32) as f64 + grow
            && py >= self.y as f64 - grow
            && py <= (self.y + self.height as i32) as f64 + grow
    }
}

/// The pixel of the data point `(x, y)` in a plotting area of `plot` pixels showing
/// `xr` by `yr` (origin at the top left).
pub fn plot_pixel(
    plot: (u32, u32),
    xr: &std::ops::Range<f64>,
    yr: &std::ops::Range<f64>,
    (x, y): (f64, f64),
) -> (f64, f64) {
    let (w, h) = (
        plot.0.saturating_sub(1) as f64,
        plot.1.saturating_sub(1) as f64,
    );
    (
        (x - xr.start) / (xr.end - xr.start) * w,
        (yr.end - y) / (yr.end - yr.start) * h,
    )
}

/// Size of a legend of entries whose texts are `widths` pixels wide, in `columns` columns.
fn legend_size(widths: &[u32], columns: usize) -> (u32, u32) {
    let columns = columns.max(1);
    let rows = widths.len().div_ceil(columns) as u32;
    let column_widths: u32 = (0..columns)
        .map(|c| {
            let text = widths
                .iter()
                .skip(c)
                .step_by(columns)
                .max()
                .copied()
                .unwrap_or(0);
            LEGEND_SAMPLE + LEGEND_GAP + text
        })
        .sum();
    let gaps = LEGEND_COLUMN_GAP * (columns as u32 - 1);
    (
        2 * LEGEND_PAD + column_widths + gaps,
        2 * LEGEND_PAD + rows * LEGEND_ROW - 6,
    )
}

/// How many sampled points of the lines fall into `placement`'s box (grown by the line
/// width): every segment is sampled at least once per pixel, so a line crossing the box
/// counts even where it has no data point inside.
fn legend_hits(
    placement: &LegendPlacement,
    plot: (u32, u32),
    xr: &std::ops::Range<f64>,
    series: &[Series],
) -> usize {
    let yr = &placement.y_range;
    let mut hits = 0;
    for s in series {
        for run in finite_runs(&s.x, &s.y) {
            let px: Vec<(f64, f64)> = run.iter().map(|&p| plot_pixel(plot, xr, yr, p)).collect();
            if let [only] = px.as_slice() {
                hits += usize::from(placement.covers(only.0, only.1, 3.0));
            }
            for pair in px.windows(2) {
                let ((x0, y0), (x1, y1)) = (pair[0], pair[1]);
                let steps = ((x1 - x0).abs().max((y1 - y0).abs()).ceil() as usize).clamp(1, 10_000);
                for k in 0..=steps {
                    let f = k as f64 / steps as f64;
                    let (x, y) = (x0 + f * (x1 - x0), y0 + f * (y1 - y0));
                    hits += usize::from(placement.covers(x, y, 3.0));
                }
            }
        }
    }
    hits
}

/// Where the legend of `series` goes in a plotting area of `plot` pixels showing `xr` by
/// `yr`; `widths` are the pixel widths of the entries' texts.
///
/// The box goes in the first of the positions upper right, upper left, lower right, lower
/// left, upper centre, lower centre, middle right and middle left that no line passes
/// through, first as one column, then as two. If every position touches the data, the
/// vertical range is extended upwards (by at most [`LEGEND_MAX_HEADROOM`] of the plot)
/// so that the legend sits above the data, in the upper position with the fewest data;
/// a plot too small for that gets the position with the fewest data.
pub fn place_legend(
    plot: (u32, u32),
    widths: &[u32],
    xr: &std::ops::Range<f64>,
    yr: &std::ops::Range<f64>,
    series: &[Series],
) -> LegendPlacement {
    let (pw, ph) = (plot.0 as i32, plot.1 as i32);
    let candidates = |columns: usize, yr: &std::ops::Range<f64>| {
        let (w, h) = legend_size(widths, columns);
        let (w_, h_) = (w as i32, h as i32);
        let (left, right, centre) = (LEGEND_OFFSET, pw - LEGEND_OFFSET - w_, (pw - w_) / 2);
        let (top, bottom, middle) = (LEGEND_OFFSET, ph - LEGEND_OFFSET - h_, (ph - h_) / 2);
        [
            (right, top),
            (left, top),
            (right, bottom),
            (left, bottom),
            (centre, top),
            (centre, bottom),
            (right, middle),
            (left, middle),
        ]
        .map(|(x, y)| LegendPlacement {
            x,
            y,
            width: w,
            height: h,
            columns,
            y_range: yr.clone(),
        })
    };
    let fits = |p: &LegendPlacement| p.x >= 0 && p.y >= 0;
    let two = widths.len() > 1;
    for columns in if two { vec![1, 2] } else { vec![1] } {
        if let Some(p) = candidates(columns, yr)
            .into_iter()
            .filter(fits)
            .find(|p| legend_hits(p, plot, xr, series) == 0)
        {
            return p;
        }
    }
    // Make room above the data, with the lower legend (two columns if they fit).
    let columns = if two && legend_size(widths, 2).0 as i32 + 2 * LEGEND_OFFSET <= pw {
        2
    } else {
        1
    };
    let (_, h) = legend_size(widths, columns);
    let share = (h as f64 + 2.0 * LEGEND_OFFSET as f64 + 4.0) / ph.max(1) as f64;
    if share < LEGEND_MAX_HEADROOM {
        let span = yr.end - yr.start;
        let extended = yr.start..yr.start + span / (1.0 - share);
        if let Some(p) = candidates(columns, &extended)
            .into_iter()
            .filter(|p| p.y == LEGEND_OFFSET && fits(p))
            .min_by_key(|p| legend_hits(p, plot, xr, series))
        {
            return p;
        }
    }
    // the one-column placement crossing the fewest points (the first on ties)
    let [first, rest @ ..] = candidates(1, yr);
    rest.into_iter().fold(first, |best, p| {
        if legend_hits(&p, plot, xr, series) < legend_hits(&best, plot, xr, series) {
            p
        } else {
            best
        }
    })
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

/// Draw the figure title in the top band, set by [`title_layout`] to fit the canvas
/// width; returns the area below it.
pub(super) fn titled<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
) -> Result<DrawingArea<DB, Shift>, String> {
    let (top, body) = root.split_vertically(TITLE_BAND);
    let (w, h) = top.dim_in_pixel();
    let layout = title_layout(title, w);
    let style = title_font(layout.size).pos(Pos::new(HPos::Center, VPos::Center));
    let n = layout.lines.len() as f64;
    // Lines 1.1 sizes apart, centred on the band as a block.
    let step = 1.1 * layout.size as f64;
    for (i, line) in layout.lines.iter().enumerate() {
        let y = h as f64 / 2.0 + (i as f64 - (n - 1.0) / 2.0) * step;
        top.draw(&Text::new(
            line.clone(),
            (w as i32 / 2, y.round() as i32),
            style.clone(),
        ))
        .map_err(text)?;
    }
    Ok(body)
}

/// What a legend entry shows before its text.
#[derive(Debug, Clone, Copy)]
enum Sample {
    Line(Style),
    Band(usize),
}

/// The light fill of a band of palette colour `colour`.
fn band_fill(colour: usize) -> ShapeStyle {
    self::colour(colour).mix(0.2).filled()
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
    let styles = distinct_styles(&panel.series.iter().map(|s| s.style).collect::<Vec<_>>());
    let mut entries: Vec<(&str, Sample)> = panel
        .series
        .iter()
        .zip(&styles)
        .map(|(s, &st)| (s.label.as_str(), Sample::Line(st)))
        .collect();
    entries.extend(
        panel
            .bands
            .iter()
            .map(|b| (b.label.as_str(), Sample::Band(b.colour))),
    );
    let widths: Vec<u32> = entries
        .iter()
        .map(|e| text_width(e.0, LEGEND_SIZE))
        .collect();
    // The caption as plotters' ChartBuilder would set it, but drawn first, so that the
    // plotting area is known (building a chart without caption draws nothing) before the
    // legend placement decides the vertical range.
    let body = area
        .margin(12, 12, 12, 12)
        .titled(&panel.title, font(CAPTION_SIZE))
        .map_err(text)?;
    let plot = ChartBuilder::on(&body)
        .x_label_area_size(48)
        .y_label_area_size(84)
        .build_cartesian_2d(xr.clone(), yr.clone())
        .map_err(text)?
        .plotting_area()
        .dim_in_pixel();
    let placement = place_legend(plot, &widths, &xr, &yr, &panel.series);
    let yr = placement.y_range.clone();
    let mut chart = ChartBuilder::on(&body)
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
    for b in &panel.bands {
        if !(b.from.is_finite() && b.to.is_finite()) {
            continue;
        }
        let (from, to) = (b.from.min(b.to).max(xr.start), b.from.max(b.to).min(xr.end));
        if from > to {
            continue;
        }
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(from, yr.start), (to, yr.end)],
                band_fill(b.colour),
            )))
            .map_err(text)?;
    }
    for (s, st) in panel.series.iter().zip(&styles) {
        let line = colour(st.colour).stroke_width(2);
        for run in finite_runs(&s.x, &s.y) {
            draw_run(&mut chart, run, st.dash, line)?;
        }
    }
    draw_legend(chart.plotting_area(), &placement, &entries)
}

/// Draw the legend box of `placement` with `entries` onto the plotting area `plot`.
fn draw_legend<DB: DrawingBackend, C: plotters::coord::CoordTranslate>(
    plot: &DrawingArea<DB, C>,
    placement: &LegendPlacement,
    entries: &[(&str, Sample)],
) -> Result<(), String> {
    let plot = plot.strip_coord_spec();
    let (x0, y0) = (placement.x, placement.y);
    let (x1, y1) = (x0 + placement.width as i32, y0 + placement.height as i32);
    plot.draw(&Rectangle::new(
        [(x0, y0), (x1, y1)],
        WHITE.mix(0.85).filled(),
    ))
    .map_err(text)?;
    plot.draw(&Rectangle::new(
        [(x0, y0), (x1, y1)],
        RGBColor(160, 160, 160),
    ))
    .map_err(text)?;
    let columns = placement.columns.max(1);
    let widths: Vec<u32> = entries
        .iter()
        .map(|e| text_width(e.0, LEGEND_SIZE))
        .collect();
    let mut left = x0 + LEGEND_PAD as i32;
    for c in 0..columns {
        let text_w = widths
            .iter()
            .skip(c)
            .step_by(columns)
            .max()
            .copied()
            .unwrap_or(0);
        for (r, (label, sample)) in entries.iter().skip(c).step_by(columns).enumerate() {
            let y = y0 + (LEGEND_PAD + r as u32 * LEGEND_ROW) as i32 + 8;
            match *sample {
                Sample::Line(st) => {
                    let line = colour(st.colour).stroke_width(2);
                    plot.draw(&legend_line(left, y, st.dash, line))
                        .map_err(text)?;
                }
                Sample::Band(c) => {
                    let rect = [(left, y - 7), (left + LEGEND_SAMPLE as i32, y + 7)];
                    plot.draw(&Rectangle::new(rect, band_fill(c)))
                        .map_err(text)?;
                    plot.draw(&Rectangle::new(rect, colour(c).mix(0.6)))
                        .map_err(text)?;
                }
            }
            plot.draw(&Text::new(
                label.to_string(),
                (left + (LEGEND_SAMPLE + LEGEND_GAP) as i32, y),
                font(LEGEND_SIZE).pos(Pos::new(HPos::Left, VPos::Center)),
            ))
            .map_err(text)?;
        }
        left += (LEGEND_SAMPLE + LEGEND_GAP + text_w + LEGEND_COLUMN_GAP) as i32;
    }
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

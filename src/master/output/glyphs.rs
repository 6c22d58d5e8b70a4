//! Evenly spaced text in the PNG figures: a drawing back end that is plotters'
//! `BitMapBackend` in everything but text, which it lays out and rasterizes glyph by glyph
//! with `ab_glyph` itself.
//!
//! Why: plotters 0.3.7's `ab_glyph` text path places every glyph's bitmap at the pen
//! position truncated to a whole pixel and drops the glyph's left side bearing, so letters
//! with a small bearing ("r", "l") sit too close to the one before and round letters ("o")
//! too far: the uneven spacing of its PNG labels. Here each glyph is positioned at its
//! fractional pen position (advance plus kerning, in f32) and rasterized there by
//! `ab_glyph`, bearing included, with anti-aliased coverage blended into the bitmap.
//!
//! What stays as plotters does it, so layouts do not move: the text box is the advance
//! width by `size / 1.24` high, the baseline lies `size / 2` below the box's top, the anchor
//! (left/centre/right, top/centre/bottom) and the quarter-turn rotations are applied to that
//! box. The font is DejaVu Sans, regular or bold as the style asks (the figures register no
//! other), embedded from the `dejavu` crate.

use ab_glyph::{point, Font, FontRef, GlyphId, ScaleFont};
use plotters::prelude::BitMapBackend;
use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind,
    FontStyle,
};
use std::sync::OnceLock;

/// plotters' text box height per point of font size (its `ab_glyph` layout).
const BOX_PER_SIZE: f64 = 1.0 / 1.24;

/// The embedded font could not be parsed (never with the bytes of the `dejavu` crate).
#[derive(Debug)]
struct BadFont;

impl std::fmt::Display for BadFont {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("the embedded DejaVu Sans font could not be parsed")
    }
}

impl std::error::Error for BadFont {}

/// DejaVu Sans, bold for [`FontStyle::Bold`], else regular; parsed once per process.
fn font(style: FontStyle) -> Option<&'static FontRef<'static>> {
    static REGULAR: OnceLock<Option<FontRef<'static>>> = OnceLock::new();
    static BOLD: OnceLock<Option<FontRef<'static>>> = OnceLock::new();
    let (cell, bytes) = match style {
        FontStyle::Bold => (&BOLD, dejavu::sans::bold()),
        _ => (&REGULAR, dejavu::sans::regular()),
    };
    cell.get_or_init(|| FontRef::try_from_slice(bytes).ok())
        .as_ref()
}

/// The glyphs of `text` with their pen positions [px] from the start of the line, and the
/// line's advance width [px], at `size` px.
fn layout(font: &FontRef<'static>, size: f32, text: &str) -> (Vec<(GlyphId, f32)>, f32) {
    let scaled = font.as_scaled(size);
    let mut pen = 0.0f32;
    let mut prev: Option<GlyphId> = None;
    let mut glyphs = Vec::with_capacity(text.len());
    for c in text.chars() {
        let id = scaled.glyph_id(c);
        if let Some(p) = prev {
            pen += scaled.kern(p, id);
        }
        glyphs.push((id, pen));
        pen += scaled.h_advance(id);
        prev = Some(id);
    }
    (glyphs, pen)
}

/// plotters' bitmap back end with text drawn by [`layout`] (see the module doc).
pub struct EvenText<'a>(pub BitMapBackend<'a>);

impl<'a> DrawingBackend for EvenText<'a> {
    type ErrorType = <BitMapBackend<'a> as DrawingBackend>::ErrorType;

    fn get_size(&self) -> (u32, u32) {
        self.0.get_size()
    }

    fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.ensure_prepared()
    }

    fn present(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.present()
    }

    fn draw_pixel(
        &mut self,
        point: BackendCoord,
        color: BackendColor,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.draw_pixel(point, color)
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.draw_line(from, to, style)
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.draw_rect(upper_left, bottom_right, style, fill)
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.draw_path(path, style)
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.draw_circle(center, radius, style, fill)
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.fill_polygon(vert, style)
    }

    fn blit_bitmap(
        &mut self,
        pos: BackendCoord,
        size: (u32, u32),
        src: &[u8],
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.0.blit_bitmap(pos, size, src)
    }

    fn estimate_text_size<T: BackendTextStyle>(
        &self,
        text: &str,
        style: &T,
    ) -> Result<(u32, u32), DrawingErrorKind<Self::ErrorType>> {
        let f =
            font(style.style()).ok_or_else(|| DrawingErrorKind::FontError(Box::new(BadFont)))?;
        let (_, width) = layout(f, style.size() as f32, text);
        Ok((
            width.ceil().max(0.0) as u32,
            (style.size() * BOX_PER_SIZE) as u32,
        ))
    }

    fn draw_text<T: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &T,
        pos: BackendCoord,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        let color = style.color();
        if color.alpha == 0.0 {
            return Ok(());
        }
        let f =
            font(style.style()).ok_or_else(|| DrawingErrorKind::FontError(Box::new(BadFont)))?;
        let size = style.size() as f32;
        let (glyphs, width) = layout(f, size, text);
        let height = (style.size() * BOX_PER_SIZE) as i32;
        let dx = match style.anchor().h_pos {
            HPos::Left => 0.0,
            HPos::Right => -width,
            HPos::Center => -width / 2.0,
        };
        let dy = match style.anchor().v_pos {
            VPos::Top => 0,
            VPos::Center => -height / 2,
            VPos::Bottom => -height,
        };
        let turn = style.transform();
        let (w, h) = self.get_size();
        for (id, pen) in glyphs {
            let glyph = id.with_scale_and_position(size, point(pen + dx, size / 2.0));
            let Some(outline) = f.outline_glyph(glyph) else {
                continue; // a space
            };
            let b = outline.px_bounds();
            let (x0, y0) = (b.min.x as i32, b.min.y as i32 + dy);
            let mut pixels = Vec::new();
            outline.draw(|x, y, coverage| {
                if coverage > 0.0 {
                    pixels.push((x0 + x as i32, y0 + y as i32, coverage));
                }
            });
            for (x, y, coverage) in pixels {
                let (x, y) = turn.transform(x, y);
                let (x, y) = (pos.0 + x, pos.1 + y);
                if x >= 0 && y >= 0 && (x as u32) < w && (y as u32) < h {
                    let c = BackendColor {
                        alpha: color.alpha * f64::from(coverage.min(1.0)),
                        rgb: color.rgb,
                    };
                    self.0.draw_pixel((x, y), c)?;
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use plotters::prelude::*;
    use plotters::style::text_anchor::Pos;

    const W: u32 = 400;
    const H: u32 = 60;
    const SIZE: f64 = 24.0;

    /// `text` drawn black on white at (10, 10), anchored top-left; the columns with ink.
    fn ink_columns(text: &str) -> Vec<bool> {
        let mut buf = vec![255u8; (W * H * 3) as usize];
        {
            let mut b = EvenText(BitMapBackend::with_buffer(&mut buf, (W, H)));
            let style = TextStyle::from(("sans-serif", SIZE).into_font())
                .color(&BLACK)
                .pos(Pos::new(HPos::Left, VPos::Top));
            b.draw_text(text, &style, (10, 10)).expect("draw");
            b.present().expect("present");
        }
        (0..W as usize)
            .map(|x| (0..H as usize).any(|y| buf[(y * W as usize + x) * 3] < 128))
            .collect()
    }

    /// Left edges of the runs of ink columns.
    fn stems(ink: &[bool]) -> Vec<usize> {
        (0..ink.len())
            .filter(|&x| ink[x] && (x == 0 || !ink[x - 1]))
            .collect()
    }

    #[test]
    fn each_letter_starts_at_its_pen_position_plus_its_bearing() {
        let f = font(FontStyle::Normal).expect("font");
        let scaled = f.as_scaled(SIZE as f32);
        for c in ['l', 'o', 'T', 'W', 'r'] {
            let id = scaled.glyph_id(c);
            let bearing = scaled.h_side_bearing(id);
            let left = stems(&ink_columns(&c.to_string()))[0] as f32 - 10.0;
            assert!(
                (left - bearing).abs() <= 1.0,
                "{c}: first ink at {left} px, bearing {bearing} px"
            );
        }
    }

    #[test]
    fn repeated_letters_are_spaced_by_their_advance() {
        let f = font(FontStyle::Normal).expect("font");
        let advance = f.as_scaled(SIZE as f32).h_advance(f.glyph_id('l'));
        let s = stems(&ink_columns("llllllll"));
        assert_eq!(s.len(), 8, "{s:?}");
        for (k, x) in s.iter().enumerate() {
            let want = s[0] as f32 + k as f32 * advance;
            assert!(
                (*x as f32 - want).abs() <= 1.0,
                "stem {k} at {x}, want {want}"
            );
        }
        // and the box plotters lays out is the advance width
        let mut pixel = [0u8; 3];
        let b = EvenText(BitMapBackend::with_buffer(&mut pixel, (1, 1)));
        let style = TextStyle::from(("sans-serif", SIZE).into_font());
        let (w, h) = b.estimate_text_size("llllllll", &style).expect("size");
        assert_eq!(w, (8.0 * advance).ceil() as u32);
        assert_eq!(h, (SIZE / 1.24) as u32);
    }

    #[test]
    fn a_centred_label_is_centred_on_its_anchor() {
        let mut buf = vec![255u8; (W * H * 3) as usize];
        {
            let mut b = EvenText(BitMapBackend::with_buffer(&mut buf, (W, H)));
            let style = TextStyle::from(("sans-serif", SIZE).into_font())
                .color(&BLACK)
                .pos(Pos::new(HPos::Center, VPos::Center));
            b.draw_text("HIH", &style, (200, 30)).expect("draw");
            b.present().expect("present");
        }
        let ink: Vec<usize> = (0..W as usize)
            .filter(|&x| (0..H as usize).any(|y| buf[(y * W as usize + x) * 3] < 128))
            .collect();
        let mid = (ink[0] + ink[ink.len() - 1]) as f64 / 2.0;
        assert!(
            (mid - 200.0).abs() <= 1.5,
            "ink {}..{}",
            ink[0],
            ink[ink.len() - 1]
        );
    }
}

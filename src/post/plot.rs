//! Line charts as SVG text or PNG images, from one layout: stacked panels, each with axes,
//! ticks, labels, a legend and one polyline per series. The PNG is drawn by a small rasteriser
//! with a built-in 8x8 bitmap font (font8x8) and encoded by the pure-Rust `png` crate, so it
//! needs no system fonts or libraries.

use std::fmt::Write as _;

/// One line: x and y of equal length (non-finite points are skipped).
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub name: String,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
}

/// One panel.
#[derive(Debug, Clone, PartialEq)]
pub struct Chart {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    /// Mark each point with a square.
    pub markers: bool,
}

/// Panels stacked top to bottom.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    pub panels: Vec<Chart>,
    pub width: u32,
    pub panel_height: u32,
}

const PALETTE: [(u8, u8, u8); 8] =
    [(31, 119, 180), (214, 39, 40), (44, 160, 44), (255, 127, 14), (148, 103, 189), (140, 86, 75), (227, 119, 194), (23, 190, 207)];
const GREY: (u8, u8, u8) = (200, 200, 200);
const BLACK: (u8, u8, u8) = (0, 0, 0);

/// Drawing primitives both outputs provide (pixel coordinates, y down).
trait Canvas {
    fn line(&mut self, pts: &[(f64, f64)], color: (u8, u8, u8), width: f64);
    fn rect(&mut self, x: f64, y: f64, w: f64, h: f64, color: (u8, u8, u8));
    /// Text with its left (anchor 0), centre (1) or right (2) end at x, centred on y; rotated
    /// a quarter turn counter-clockwise when `vertical`.
    fn text(&mut self, x: f64, y: f64, s: &str, anchor: u8, vertical: bool);
}

/// Character width of the text both outputs use, in pixels.
const CHAR_W: f64 = 8.0;

/// A "nice" tick step for a range: 1, 2 or 5 times a power of ten, about `n` ticks.
pub fn nice_step(range: f64, n: usize) -> f64 {
    if !(range > 0.0) || !range.is_finite() {
        return 1.0;
    }
    let raw = range / n.max(1) as f64;
    let p = 10f64.powf(raw.log10().floor());
    let m = raw / p;
    let f = if m <= 1.0 {
        1.0
    } else if m <= 2.0 {
        2.0
    } else if m <= 5.0 {
        5.0
    } else {
        10.0
    };
    f * p
}

fn tick_label(v: f64, step: f64) -> String {
    let v = if v.abs() < step * 1e-9 { 0.0 } else { v };
    if v != 0.0 && (v.abs() >= 1e6 || v.abs() < 1e-3) {
        return format!("{v:.2e}");
    }
    let d = (-step.log10().floor()).max(0.0) as usize;
    format!("{v:.d$}")
}

fn bounds(vals: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in vals.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo <= 1e-12 * hi.abs().max(1.0) {
        let d = if lo == 0.0 { 1.0 } else { 0.05 * lo.abs() };
        return (lo - d, hi + d);
    }
    (lo, hi)
}

fn draw_chart(c: &mut dyn Canvas, chart: &Chart, x0: f64, y0: f64, w: f64, h: f64) {
    let (left, right, top, bottom) = (90.0, 20.0, 34.0, 52.0);
    let (px, py, pw, ph) = (x0 + left, y0 + top, w - left - right, h - top - bottom);
    let (xlo, xhi) = bounds(chart.series.iter().flat_map(|s| s.x.iter().copied()));
    let (ylo, yhi) = bounds(chart.series.iter().flat_map(|s| s.y.iter().copied()));
    let (xs, ys) = (nice_step(xhi - xlo, 6), nice_step(yhi - ylo, 5));
    let (xlo, xhi) = ((xlo / xs).floor() * xs, (xhi / xs).ceil() * xs);
    let (ylo, yhi) = ((ylo / ys).floor() * ys, (yhi / ys).ceil() * ys);
    let mx = |x: f64| px + (x - xlo) / (xhi - xlo) * pw;
    let my = |y: f64| py + ph - (y - ylo) / (yhi - ylo) * ph;
    c.text(x0 + w / 2.0, y0 + 14.0, &chart.title, 1, false);
    let mut k = 0;
    loop {
        let v = xlo + k as f64 * xs;
        if v > xhi + 1e-9 * xs || k > 100 {
            break;
        }
        c.line(&[(mx(v), py), (mx(v), py + ph)], GREY, 1.0);
        c.text(mx(v), py + ph + 12.0, &tick_label(v, xs), 1, false);
        k += 1;
    }
    k = 0;
    loop {
        let v = ylo + k as f64 * ys;
        if v > yhi + 1e-9 * ys || k > 100 {
            break;
        }
        c.line(&[(px, my(v)), (px + pw, my(v))], GREY, 1.0);
        c.text(px - 6.0, my(v), &tick_label(v, ys), 2, false);
        k += 1;
    }
    c.line(&[(px, py), (px, py + ph), (px + pw, py + ph), (px + pw, py), (px, py)], BLACK, 1.0);
    c.text(px + pw / 2.0, py + ph + 34.0, &chart.x_label, 1, false);
    c.text(x0 + 14.0, py + ph / 2.0, &chart.y_label, 1, true);
    for (i, s) in chart.series.iter().enumerate() {
        let color = PALETTE[i % PALETTE.len()];
        let pts: Vec<(f64, f64)> = s.x.iter().zip(&s.y).filter(|(x, y)| x.is_finite() && y.is_finite()).map(|(&x, &y)| (mx(x), my(y))).collect();
        c.line(&pts, color, 1.5);
        if chart.markers {
            for &(x, y) in &pts {
                c.rect(x - 3.0, y - 3.0, 6.0, 6.0, color);
            }
        }
    }
    // Legend, top right inside the plot, on a white box over the lines.
    let widest = chart.series.iter().map(|s| s.name.chars().count()).max().unwrap_or(0) as f64 * CHAR_W;
    if !chart.series.is_empty() {
        let (bx, by, bw, bh) = (px + pw - widest - 46.0, py + 4.0, widest + 42.0, 14.0 * chart.series.len() as f64 + 2.0);
        c.rect(bx, by, bw, bh, (255, 255, 255));
        c.line(&[(bx, by), (bx + bw, by), (bx + bw, by + bh), (bx, by + bh), (bx, by)], GREY, 1.0);
    }
    for (i, s) in chart.series.iter().enumerate() {
        let color = PALETTE[i % PALETTE.len()];
        let ly = py + 12.0 + 14.0 * i as f64;
        let lx = px + pw - 6.0 - widest;
        c.line(&[(lx - 28.0, ly), (lx - 6.0, ly)], color, 2.0);
        c.text(lx, ly, &s.name, 0, false);
    }
}

fn draw(fig: &Figure, c: &mut dyn Canvas) {
    for (i, p) in fig.panels.iter().enumerate() {
        draw_chart(c, p, 0.0, i as f64 * fig.panel_height as f64, fig.width as f64, fig.panel_height as f64);
    }
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

struct Svg(String);

impl Canvas for Svg {
    fn line(&mut self, pts: &[(f64, f64)], (r, g, b): (u8, u8, u8), width: f64) {
        if pts.len() < 2 {
            return;
        }
        let mut d = String::new();
        for (x, y) in pts {
            let _ = write!(d, "{x:.2},{y:.2} ");
        }
        let _ = writeln!(self.0, "<polyline fill=\"none\" stroke=\"rgb({r},{g},{b})\" stroke-width=\"{width}\" points=\"{}\"/>", d.trim_end());
    }
    fn rect(&mut self, x: f64, y: f64, w: f64, h: f64, (r, g, b): (u8, u8, u8)) {
        let _ = writeln!(self.0, "<rect x=\"{x:.2}\" y=\"{y:.2}\" width=\"{w:.2}\" height=\"{h:.2}\" fill=\"rgb({r},{g},{b})\"/>");
    }
    fn text(&mut self, x: f64, y: f64, s: &str, anchor: u8, vertical: bool) {
        let a = ["start", "middle", "end"][anchor.min(2) as usize];
        let rot = if vertical { format!(" transform=\"rotate(-90 {x:.2} {y:.2})\"") } else { String::new() };
        let _ = writeln!(self.0, "<text x=\"{x:.2}\" y=\"{:.2}\" text-anchor=\"{a}\"{rot}>{}</text>", y + 4.0, esc(s));
    }
}

/// An RGB image.
struct Raster {
    w: usize,
    h: usize,
    px: Vec<u8>,
}

impl Raster {
    fn put(&mut self, x: i64, y: i64, (r, g, b): (u8, u8, u8)) {
        if x >= 0 && y >= 0 && (x as usize) < self.w && (y as usize) < self.h {
            let i = 3 * (y as usize * self.w + x as usize);
            self.px[i..i + 3].copy_from_slice(&[r, g, b]);
        }
    }
    fn dot(&mut self, x: f64, y: f64, width: f64, c: (u8, u8, u8)) {
        let r = ((width - 1.0) / 2.0).max(0.0);
        let (x0, x1, y0, y1) = ((x - r).round() as i64, (x + r).round() as i64, (y - r).round() as i64, (y + r).round() as i64);
        for yy in y0..=y1 {
            for xx in x0..=x1 {
                self.put(xx, yy, c);
            }
        }
    }
}

impl Canvas for Raster {
    fn line(&mut self, pts: &[(f64, f64)], c: (u8, u8, u8), width: f64) {
        for p in pts.windows(2) {
            let ((xa, ya), (xb, yb)) = (p[0], p[1]);
            let n = ((xb - xa).abs().max((yb - ya).abs()).ceil() as usize).clamp(1, 100_000);
            for k in 0..=n {
                let t = k as f64 / n as f64;
                self.dot(xa + t * (xb - xa), ya + t * (yb - ya), width, c);
            }
        }
    }
    fn rect(&mut self, x: f64, y: f64, w: f64, h: f64, c: (u8, u8, u8)) {
        for yy in y.round() as i64..(y + h).round() as i64 {
            for xx in x.round() as i64..(x + w).round() as i64 {
                self.put(xx, yy, c);
            }
        }
    }
    fn text(&mut self, x: f64, y: f64, s: &str, anchor: u8, vertical: bool) {
        use font8x8::UnicodeFonts;
        let len = s.chars().count() as f64 * CHAR_W;
        let start = match anchor {
            0 => 0.0,
            1 => -len / 2.0,
            _ => -len,
        };
        for (i, ch) in s.chars().enumerate() {
            let glyph = font8x8::BASIC_FONTS.get(ch).or_else(|| font8x8::LATIN_FONTS.get(ch)).unwrap_or([0; 8]);
            for (gy, row) in glyph.iter().enumerate() {
                for gx in 0..8 {
                    if row & (1 << gx) != 0 {
                        let along = start + i as f64 * CHAR_W + gx as f64;
                        let across = gy as f64 - 4.0;
                        let (px, py) = if vertical { (x + across, y - along) } else { (x + along, y + across) };
                        self.put(px.round() as i64, py.round() as i64, BLACK);
                    }
                }
            }
        }
    }
}

impl Figure {
    pub fn height(&self) -> u32 {
        self.panel_height * self.panels.len().max(1) as u32
    }

    /// The figure as an SVG document.
    pub fn svg(&self) -> String {
        let (w, h) = (self.width, self.height());
        let mut s = Svg(format!(
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" font-family=\"monospace\" font-size=\"12\">\n<rect x=\"0\" y=\"0\" width=\"{w}\" height=\"{h}\" fill=\"white\"/>\n"
        ));
        draw(self, &mut s);
        s.0.push_str("</svg>\n");
        s.0
    }

    /// The figure as a PNG file (8-bit RGB).
    pub fn png(&self) -> Vec<u8> {
        let (w, h) = (self.width as usize, self.height() as usize);
        let mut r = Raster { w, h, px: vec![255; 3 * w * h] };
        draw(self, &mut r);
        let mut buf = Vec::new();
        {
            let mut enc = png::Encoder::new(&mut buf, w as u32, h as u32);
            enc.set_color(png::ColorType::Rgb);
            enc.set_depth(png::BitDepth::Eight);
            // Writing into a Vec cannot fail on I/O; the encoder only fails on bad sizes.
            if let Ok(mut wr) = enc.write_header() {
                let _ = wr.write_image_data(&r.px);
            }
        }
        buf
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fig() -> Figure {
        Figure {
            panels: vec![Chart {
                title: "T".into(),
                x_label: "x".into(),
                y_label: "y".into(),
                series: vec![Series { name: "a".into(), x: vec![0.0, 1.0, 2.0], y: vec![0.0, 1.0, 4.0] }],
                markers: true,
            }],
            width: 300,
            panel_height: 200,
        }
    }

    #[test]
    fn nice_steps() {
        assert_eq!(nice_step(10.0, 5), 2.0);
        assert_eq!(nice_step(0.7, 6), 0.2);
        assert_eq!(nice_step(100.0, 4), 50.0);
    }

    #[test]
    fn svg_has_lines_and_labels() {
        let s = fig().svg();
        assert!(s.starts_with("<?xml") && s.trim_end().ends_with("</svg>"));
        assert!(s.contains(">T</text>") && s.contains(">a</text>"));
        assert!(s.matches("<polyline").count() >= 4);
    }

    #[test]
    fn png_is_a_png_with_the_size() {
        let p = fig().png();
        assert_eq!(&p[..8], b"\x89PNG\r\n\x1a\n");
        assert_eq!(u32::from_be_bytes(p[16..20].try_into().unwrap()), 300);
        assert_eq!(u32::from_be_bytes(p[20..24].try_into().unwrap()), 200);
    }
}

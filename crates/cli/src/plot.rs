//! Figures: hull body plan, RAO curves, and the sweep's pseudo-transfer functions in the layout of
//! the paper's Figures 14–15. PNG or SVG by the output file's extension. Text is rendered with the
//! DejaVu Sans font committed in `assets/` (registered with plotters at first use), so no system
//! font or fontconfig is needed.

use std::path::Path;
use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::error::{CliError, CliResult};

static FONT: &[u8] = include_bytes!("../../../assets/DejaVuSans.ttf");
static REGISTER: Once = Once::new();

fn register_font() {
    REGISTER.call_once(|| {
        for family in ["sans-serif", "serif", "monospace"] {
            // The committed font is a valid TTF; a failure would only leave text unrendered.
            let _ = plotters::style::register_font(family, FontStyle::Normal, FONT);
        }
    });
}

/// Image format chosen from the extension of the output path.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ImageFormat {
    /// Portable Network Graphics.
    Png,
    /// Scalable Vector Graphics.
    Svg,
}

impl ImageFormat {
    /// From `path`'s extension (`.png` or `.svg`, case-insensitive); bad input otherwise.
    pub fn from_path(flag: &str, path: &Path) -> CliResult<Self> {
        match path
            .extension()
            .and_then(|e| e.to_str())
            .map(|e| e.to_ascii_lowercase())
            .as_deref()
        {
            Some("png") => Ok(ImageFormat::Png),
            Some("svg") => Ok(ImageFormat::Svg),
            _ => Err(CliError::input(format!(
                "--{flag}: `{}` must end in .png or .svg",
                path.display()
            ))),
        }
    }
}

/// Something that can draw itself on any plotters backend.
pub trait Figure {
    /// Image size in pixels.
    fn size(&self) -> (u32, u32);
    /// Draws the figure on `root`.
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String>;
}

/// Renders `figure` to `path` (PNG or SVG by extension; `flag` names the option for errors).
pub fn save(figure: &impl Figure, flag: &str, path: &Path) -> CliResult<()> {
    let format = ImageFormat::from_path(flag, path)?;
    register_font();
    let size = figure.size();
    let fail =
        |e: String| CliError::runtime(format!("{}: cannot draw figure: {e}", path.display()));
    match format {
        ImageFormat::Png => {
            let root = BitMapBackend::new(path, size).into_drawing_area();
            figure.draw(&root).map_err(fail)?;
            root.present().map_err(|e| fail(e.to_string()))?;
        }
        ImageFormat::Svg => {
            let root = SVGBackend::new(path, size).into_drawing_area();
            figure.draw(&root).map_err(fail)?;
            root.present().map_err(|e| fail(e.to_string()))?;
        }
    }
    Ok(())
}

fn s<E: std::fmt::Debug>(e: E) -> String {
    format!("{e:?}")
}

/// Range padded by 5% on each side (and a unit range if empty or degenerate).
fn padded(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() || !hi.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo < 1e-12 {
        return (lo - 0.5, hi + 0.5);
    }
    let pad = 0.05 * (hi - lo);
    (lo - pad, hi + pad)
}

/// The body plan of a hull: sections forward of midship on the right (+y), aft of midship on the
/// left (−y, mirrored), midship on both sides; centreline and design waterline drawn.
pub struct BodyPlan<'a> {
    /// The hull.
    pub hull: &'a hydro_coeffs::hull::Hull,
}

impl Figure for BodyPlan<'_> {
    fn size(&self) -> (u32, u32) {
        let (w, h) = self.extent();
        let aspect = (h / w).clamp(0.2, 2.0);
        (1000, (1000.0 * aspect) as u32 + 80)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let hull = self.hull;
        root.fill(&WHITE).map_err(s)?;
        let (ymax, zmax) = self.limits();
        let mut chart = ChartBuilder::on(root)
            .caption(format!("Body plan — {}", hull.name), ("sans-serif", 20))
            .margin(15)
            .x_label_area_size(40)
            .y_label_area_size(55)
            .build_cartesian_2d(-ymax..ymax, 0.0..zmax)
            .map_err(s)?;
        chart
            .configure_mesh()
            .x_desc("half-breadth y [m]    (aft body ←  |  → fore body)")
            .y_desc("z above baseline [m]")
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(s)?;
        let aft = RGBColor(200, 40, 40);
        let fore = RGBColor(30, 60, 200);
        for st in &hull.stations {
            if st.x >= 0.0 {
                chart
                    .draw_series(LineSeries::new(
                        st.points.iter().map(|p| (p[0], p[1])),
                        fore.stroke_width(1),
                    ))
                    .map_err(s)?;
            }
            if st.x <= 0.0 {
                chart
                    .draw_series(LineSeries::new(
                        st.points.iter().map(|p| (-p[0], p[1])),
                        aft.stroke_width(1),
                    ))
                    .map_err(s)?;
            }
        }
        chart
            .draw_series(LineSeries::new(
                [(-ymax, hull.draft), (ymax, hull.draft)],
                BLACK.stroke_width(1),
            ))
            .map_err(s)?
            .label(format!("design waterline T = {} m", hull.draft))
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLACK));
        chart
            .draw_series(LineSeries::new(
                [(0.0, 0.0), (0.0, zmax)],
                BLACK.mix(0.5).stroke_width(1),
            ))
            .map_err(s)?;
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperLeft)
            .draw()
            .map_err(s)?;
        Ok(())
    }
}

impl BodyPlan<'_> {
    fn limits(&self) -> (f64, f64) {
        let mut ymax: f64 = 0.0;
        let mut zmax: f64 = self.hull.draft;
        for st in &self.hull.stations {
            for p in &st.points {
                if p[0].is_finite() && p[1].is_finite() {
                    ymax = ymax.max(p[0]);
                    zmax = zmax.max(p[1]);
                }
            }
        }
        let ymax = if ymax > 0.0 { ymax * 1.08 } else { 1.0 };
        let zmax = if zmax > 0.0 { zmax * 1.08 } else { 1.0 };
        (ymax, zmax)
    }

    fn extent(&self) -> (f64, f64) {
        let (y, z) = self.limits();
        (2.0 * y, z)
    }
}

/// One curve of a line panel.
pub struct Curve {
    /// Legend label.
    pub label: String,
    /// Points (x, y).
    pub points: Vec<(f64, f64)>,
    /// Colour.
    pub color: RGBColor,
    /// Marker: none, triangle up (+ peaks) or triangle down (− peaks).
    pub marker: Marker,
}

/// Point markers of a curve.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Marker {
    /// Line only.
    None,
    /// Line with upward triangles.
    Up,
    /// Line with downward triangles.
    Down,
    /// Line with circles.
    Circle,
    /// Open rings around the points, no line (marks points, e.g. clipped sweep runs).
    Ring,
}

/// One panel: title, axis labels and curves.
pub struct Panel {
    /// Panel title.
    pub title: String,
    /// x-axis label.
    pub x_label: String,
    /// y-axis label.
    pub y_label: String,
    /// Curves.
    pub curves: Vec<Curve>,
}

/// Panels side by side (the paper's Fig. 14–15 layout with two panels: heave and pitch).
pub struct Panels {
    /// Figure caption.
    pub caption: String,
    /// Panels, left to right.
    pub panels: Vec<Panel>,
}

impl Figure for Panels {
    fn size(&self) -> (u32, u32) {
        (700 * self.panels.len().max(1) as u32, 540)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        root.fill(&WHITE).map_err(s)?;
        let font = caption_font(&self.caption, self.size().0);
        let root = root
            .titled(&self.caption, ("sans-serif", font))
            .map_err(s)?;
        let areas = root.split_evenly((1, self.panels.len().max(1)));
        for (panel, area) in self.panels.iter().zip(areas.iter()) {
            draw_panel(area, panel, SeriesLabelPosition::LowerRight, true)?;
        }
        Ok(())
    }
}

/// One panel of [`spectra_figure`]: title, y label, Welch points, frequency-domain points.
pub type SpectrumPanel<'a> = (&'a str, &'a str, Vec<(f64, f64)>, Vec<(f64, f64)>);

/// The sea-state spectra figure (`simulate --sea … --plot-spectra`): one panel per signal
/// `(title, y label with units, Welch spectrum of the record, frequency-domain RAO²·S)`, both as
/// `(ω_e [rad/s], S)` points over the encounter frequency.
pub fn spectra_figure(caption: &str, panels: Vec<SpectrumPanel<'_>>) -> Panels {
    Panels {
        caption: caption.to_string(),
        panels: panels
            .into_iter()
            .map(|(title, y_label, welch, fd)| Panel {
                title: title.to_string(),
                x_label: "encounter frequency ω_e [rad/s]".to_string(),
                y_label: y_label.to_string(),
                curves: vec![
                    Curve {
                        label: "record (Welch, Hann, 50% overlap)".into(),
                        points: welch,
                        color: colors::POSITIVE,
                        marker: Marker::None,
                    },
                    Curve {
                        label: "RAO²·S (frequency domain)".into(),
                        points: fd,
                        color: colors::LINEAR,
                        marker: Marker::None,
                    },
                ],
            })
            .collect(),
    }
}

/// Panels stacked top to bottom, each `width × height` pixels (time histories, Figs 6–13;
/// damping and kernel curves, Figs 2–5), y axes not forced through zero.
pub struct Stacked {
    /// Figure caption (ship, speed, wave, variant).
    pub caption: String,
    /// Panels, top to bottom.
    pub panels: Vec<Panel>,
    /// Size of one panel in pixels.
    pub panel_size: (u32, u32),
}

impl Figure for Stacked {
    fn size(&self) -> (u32, u32) {
        let (w, h) = self.panel_size;
        (w, h * self.panels.len().max(1) as u32 + 40)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        root.fill(&WHITE).map_err(s)?;
        let font = caption_font(&self.caption, self.panel_size.0);
        let root = root
            .titled(&self.caption, ("sans-serif", font))
            .map_err(s)?;
        let areas = root.split_evenly((self.panels.len().max(1), 1));
        for (panel, area) in self.panels.iter().zip(areas.iter()) {
            draw_panel(area, panel, SeriesLabelPosition::UpperRight, false)?;
        }
        Ok(())
    }
}

/// Caption font size: 18 px, smaller for a long caption so it fits `width` pixels (DejaVu Sans
/// ≈ 0.56 em a glyph), never below 11 px.
fn caption_font(caption: &str, width: u32) -> f64 {
    let chars = caption.chars().count().max(1) as f64;
    (18.0f64).min(width as f64 / (0.56 * chars)).max(11.0)
}

/// Curves in drawing order: marked curves (nonlinear peaks) first, then the unmarked lines
/// (linear / frequency domain) on top, so the reference line stays visible over the markers.
fn drawing_order(curves: &[Curve]) -> impl Iterator<Item = &Curve> {
    let marked = curves.iter().filter(|c| c.marker != Marker::None);
    marked.chain(curves.iter().filter(|c| c.marker == Marker::None))
}

/// The legend glyph of a curve: its line with its marker (▲, ▼ or ◆) outlined in the middle,
/// one path in backend pixels from the legend position `(x, y)`.
fn legend_glyph(marker: Marker, color: RGBColor, (x, y): (i32, i32)) -> PathElement<(i32, i32)> {
    let c = x + 12;
    let mut path = vec![(x, y)];
    match marker {
        Marker::None => {}
        Marker::Up | Marker::Down => {
            let d = if marker == Marker::Up { 1 } else { -1 };
            path.extend([
                (c - 6, y),
                (c - 6, y + 4 * d),
                (c, y - 6 * d),
                (c + 6, y + 4 * d),
                (c - 6, y + 4 * d),
                (c + 6, y + 4 * d),
                (c + 6, y),
            ]);
        }
        Marker::Circle => path.extend([
            (c - 5, y),
            (c, y - 5),
            (c + 5, y),
            (c, y + 5),
            (c - 5, y),
            (c + 5, y),
        ]),
        // A ring alone (no line): an open octagon around the glyph's centre.
        Marker::Ring => {
            path = [
                (-7, 0),
                (-5, -5),
                (0, -7),
                (5, -5),
                (7, 0),
                (5, 5),
                (0, 7),
                (-5, 5),
                (-7, 0),
            ]
            .iter()
            .map(|&(dx, dy)| (c + dx, y + dy))
            .collect();
            return PathElement::new(path, color.stroke_width(2));
        }
    }
    path.push((x + 24, y));
    PathElement::new(path, color.stroke_width(2))
}

/// Draws one line panel on `area`: axes with readable labels, the curves (reference lines over
/// the markers), a legend with the markers. `through_zero`: the y range includes 0.
fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
    legend: SeriesLabelPosition,
    through_zero: bool,
) -> Result<(), String> {
    let all = || panel.curves.iter().flat_map(|c| c.points.iter());
    let (x0, x1) = padded(all().map(|p| p.0));
    let (mut y0, mut y1) = padded(all().map(|p| p.1));
    if through_zero {
        y0 = 0.0f64.min(all().map(|p| p.1).fold(0.0, f64::min));
    } else {
        // Room for the legend above the curves.
        y1 += 0.25 * (y1 - y0);
    }
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, ("sans-serif", 19))
        .margin(12)
        .x_label_area_size(48)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, y0..y1.max(y0 + 1e-9))
        .map_err(s)?;
    chart
        .configure_mesh()
        .x_desc(&panel.x_label)
        .y_desc(&panel.y_label)
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 17))
        .draw()
        .map_err(s)?;
    for curve in drawing_order(&panel.curves) {
        let (color, marker) = (curve.color, curve.marker);
        chart
            .draw_series(LineSeries::new(
                // A ring curve has no line; its empty series still carries the legend.
                curve
                    .points
                    .iter()
                    .copied()
                    .filter(|_| marker != Marker::Ring),
                color.stroke_width(2),
            ))
            .map_err(s)?
            .label(&curve.label)
            .legend(move |p| legend_glyph(marker, color, p));
        match curve.marker {
            Marker::None => {}
            Marker::Up => {
                chart
                    .draw_series(
                        curve
                            .points
                            .iter()
                            .map(|p| TriangleMarker::new(*p, 5, color.filled())),
                    )
                    .map_err(s)?;
            }
            Marker::Down => {
                chart
                    .draw_series(curve.points.iter().map(|p| {
                        EmptyElement::at(*p)
                            + Polygon::new(vec![(-5, -4), (5, -4), (0, 5)], color.filled())
                    }))
                    .map_err(s)?;
            }
            Marker::Circle | Marker::Ring => {
                let style = match marker {
                    Marker::Ring => color.stroke_width(2),
                    _ => color.filled(),
                };
                let radius = if marker == Marker::Ring { 8 } else { 3 };
                chart
                    .draw_series(curve.points.iter().map(|p| Circle::new(*p, radius, style)))
                    .map_err(s)?;
            }
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 15))
        .position(legend)
        .draw()
        .map_err(s)?;
    Ok(())
}

/// Colours used by the line figures.
pub mod colors {
    use plotters::style::RGBColor;
    /// Linear / frequency-domain curves.
    pub const LINEAR: RGBColor = RGBColor(0, 0, 0);
    /// Positive peaks.
    pub const POSITIVE: RGBColor = RGBColor(30, 60, 200);
    /// Negative peaks.
    pub const NEGATIVE: RGBColor = RGBColor(200, 40, 40);
    /// Nonlinear time histories.
    pub const NONLINEAR: RGBColor = RGBColor(30, 60, 200);
    /// Wave elevation and other references.
    pub const REFERENCE: RGBColor = RGBColor(120, 120, 120);
    /// Coupling terms and second curves of a panel.
    pub const SECOND: RGBColor = RGBColor(0, 140, 60);
    /// Marks of clipped runs (emergence or deck immersion).
    pub const CLIPPED: RGBColor = RGBColor(230, 140, 0);
}

#[cfg(test)]
mod tests {
    use super::*;
    use hydro_coeffs::hull::{Hull, HullParts, MassProperties, Station};

    fn box_hull() -> Hull {
        let st = |x: f64| Station {
            x,
            points: vec![[0.0, 0.0], [5.0, 0.0], [5.0, 8.0]],
        };
        let parts = HullParts {
            name: "box".into(),
            lpp: 100.0,
            draft: 4.0,
            rho: 1025.0,
            g: 9.81,
            mass: MassProperties {
                mass: 1.0,
                lcg: 0.0,
                vcg: 3.0,
                kyy: 25.0,
            },
            speed: 0.0,
            stations: vec![st(-50.0), st(0.0), st(50.0)],
        };
        Hull::new(parts, "box").unwrap()
    }

    #[test]
    fn body_plan_png_and_svg() {
        let dir = tempfile::tempdir().unwrap();
        let hull = box_hull();
        for name in ["b.png", "b.svg"] {
            let p = dir.path().join(name);
            save(&BodyPlan { hull: &hull }, "out", &p).unwrap();
            let bytes = std::fs::read(&p).unwrap();
            assert!(bytes.len() > 1000, "{name}: {} bytes", bytes.len());
        }
        let svg = std::fs::read_to_string(dir.path().join("b.svg")).unwrap();
        assert!(svg.contains("Body plan"));
        assert!(save(&BodyPlan { hull: &hull }, "out", &dir.path().join("b.jpg")).is_err());
    }

    #[test]
    fn panels_png() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("p.png");
        let curve = |m| Curve {
            label: "c".into(),
            points: vec![(0.5, 0.1), (1.0, 0.8), (2.0, 1.0)],
            color: colors::LINEAR,
            marker: m,
        };
        let fig = Panels {
            caption: "test".into(),
            panels: vec![Panel {
                title: "heave".into(),
                x_label: "λ/L".into(),
                y_label: "x3/ζa".into(),
                curves: vec![curve(Marker::None), curve(Marker::Up), curve(Marker::Down)],
            }],
        };
        save(&fig, "plot", &p).unwrap();
        assert!(std::fs::metadata(&p).unwrap().len() > 1000);
    }
}

//! Animated SVG previews: stick figures side by side, played by the browser itself (SMIL
//! `<animate>` on polyline points; no script, no dependency).
#![forbid(unsafe_code)]

use std::fmt::Write;

/// One panel: a title and a `(15, 2, T)` sequence in frame-height units (pixels / frame
/// height), so that panels from frames of different sizes share one scale and body sizes
/// compare.
pub struct Panel<'a> {
    pub title: &'a str,
    pub seq: Vec<f32>,
    pub frames: usize,
}

impl<'a> Panel<'a> {
    /// `seq` in pixels of a frame `height` pixels high.
    pub fn new(title: &'a str, seq: &[f32], frames: usize, height: f64) -> Self {
        Panel {
            title,
            seq: seq
                .iter()
                .map(|&v| (f64::from(v) / height) as f32)
                .collect(),
            frames,
        }
    }
}

/// Polylines drawn per figure: (joints, colour). Right side red, left blue (OpenPose's
/// convention of warm right / cool left).
const CHAINS: [(&[usize], &str); 6] = [
    (&[0, 1], "#555"),
    (&[1, 8], "#555"),
    (&[1, 2, 3, 4], "#d1495b"),
    (&[1, 5, 6, 7], "#2e86ab"),
    (&[8, 9, 10, 11], "#d1495b"),
    (&[8, 12, 13, 14], "#2e86ab"),
];

const PANEL_W: f64 = 360.0;
const PANEL_H: f64 = 440.0;
const TOP: f64 = 36.0;
const MARGIN: f64 = 16.0;

/// The SVG document for `panels` played at `fps`.
pub fn svg(panels: &[Panel<'_>], fps: f64) -> String {
    // The view follows each figure's hip sideways (walks stay in the panel) and keeps the
    // vertical as it is (jumps and falls show).
    let at = |p: &Panel, j: usize, c: usize, t: usize| {
        let v = |j: usize| f64::from(p.seq[(j * 2 + c) * p.frames + t]);
        if c == 0 {
            v(j) - v(8)
        } else {
            v(j)
        }
    };
    // One scale for all panels: the largest extent of any of them must fit.
    let bbox = |p: &Panel| {
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for j in 0..15 {
            for c in 0..2 {
                for t in 0..p.frames {
                    lo[c] = lo[c].min(at(p, j, c, t));
                    hi[c] = hi[c].max(at(p, j, c, t));
                }
            }
        }
        (lo, hi)
    };
    let boxes: Vec<_> = panels.iter().map(bbox).collect();
    let (aw, ah) = (PANEL_W - 2.0 * MARGIN, PANEL_H - TOP - 2.0 * MARGIN);
    let scale = boxes
        .iter()
        .map(|(lo, hi)| (aw / (hi[0] - lo[0]).max(1e-6)).min(ah / (hi[1] - lo[1]).max(1e-6)))
        .fold(f64::INFINITY, f64::min);
    let frames = panels.iter().map(|p| p.frames).max().unwrap_or(1);
    let dur = frames as f64 / fps;
    let width = PANEL_W * panels.len() as f64;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{PANEL_H}" viewBox="0 0 {width} {PANEL_H}" font-family="sans-serif">"#
    );
    let _ = writeln!(s, r##"<rect width="100%" height="100%" fill="#fafafa"/>"##);
    for (i, (p, (lo, hi))) in panels.iter().zip(&boxes).enumerate() {
        let x0 = i as f64 * PANEL_W;
        // Centre this panel's box; the ground (its lowest point) sits at the same height
        // in every panel.
        let ox = x0 + PANEL_W / 2.0 - scale * (lo[0] + hi[0]) / 2.0;
        let oy = PANEL_H - MARGIN - scale * hi[1];
        let px = |j: usize, t: usize| {
            let t = t.min(p.frames - 1);
            (ox + scale * at(p, j, 0, t), oy + scale * at(p, j, 1, t))
        };
        let _ = writeln!(
            s,
            r##"<text x="{:.1}" y="24" text-anchor="middle" font-size="18" fill="#222">{}</text>"##,
            x0 + PANEL_W / 2.0,
            p.title
        );
        if i > 0 {
            let _ = writeln!(
                s,
                r##"<line x1="{x0}" y1="8" x2="{x0}" y2="{}" stroke="#ddd"/>"##,
                PANEL_H - 8.0
            );
        }
        for (chain, colour) in CHAINS {
            let pts = |t: usize| {
                chain
                    .iter()
                    .map(|&j| {
                        let (x, y) = px(j, t);
                        format!("{x:.1},{y:.1}")
                    })
                    .collect::<Vec<_>>()
                    .join(" ")
            };
            let values: Vec<String> = (0..frames).map(pts).collect();
            let _ = writeln!(
                s,
                r#"<polyline points="{}" fill="none" stroke="{colour}" stroke-width="4" stroke-linecap="round" stroke-linejoin="round"><animate attributeName="points" dur="{dur:.3}s" repeatCount="indefinite" calcMode="discrete" values="{}"/></polyline>"#,
                values[0],
                values.join(";")
            );
        }
        let (hx, hy) = px(0, 0);
        let cx: Vec<String> = (0..frames).map(|t| format!("{:.1}", px(0, t).0)).collect();
        let cy: Vec<String> = (0..frames).map(|t| format!("{:.1}", px(0, t).1)).collect();
        let _ = writeln!(
            s,
            r##"<circle cx="{hx:.1}" cy="{hy:.1}" r="7" fill="#555"><animate attributeName="cx" dur="{dur:.3}s" repeatCount="indefinite" calcMode="discrete" values="{}"/><animate attributeName="cy" dur="{dur:.3}s" repeatCount="indefinite" calcMode="discrete" values="{}"/></circle>"##,
            cx.join(";"),
            cy.join(";")
        );
    }
    // A progress bar: where in the clip the figures are.
    let _ = writeln!(
        s,
        r##"<rect x="0" y="{}" width="0" height="4" fill="#888"><animate attributeName="width" dur="{dur:.3}s" repeatCount="indefinite" from="0" to="{width}"/></rect>"##,
        PANEL_H - 4.0
    );
    s.push_str("</svg>\n");
    s
}

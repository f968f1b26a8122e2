//! `washout report` after `washout post` on the synthetic simulate stage: the PNGs exist,
//! decode and show the data; report.md names them; report.html is self-contained and every
//! image in it loads in headless Chromium (a missing Chromium fails the test with how to
//! install it: a skipped check is no check; .ci/run installs Debian's).

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;
use washout::report::plot::decode;

fn washout(out: &Path, args: &[&str]) {
    let case = common::root().join("tests/data/config/good/post_girder_2d.yaml");
    let o = Command::new(common::exe())
        .args(args)
        .arg(&case)
        .arg("--out")
        .arg(out)
        .current_dir(common::root())
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "{args:?}: {}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
}

/// A report of the synthetic case; returns its folder.
fn report(tag: &str) -> PathBuf {
    let out = common::temp_dir(tag);
    common::synthetic::write_simulate(&out, "post_girder_2d");
    washout(&out, &["-q", "post"]);
    washout(&out, &["report"]);
    out.join("post_girder_2d/report")
}

/// Pixels of exactly `rgb` and their column span.
fn colour_span(png: &[u8], rgb: [u8; 3]) -> (usize, u32, u32, u32) {
    let (w, _, pixels) = decode(png).unwrap();
    let cols: Vec<u32> = pixels
        .chunks(3)
        .enumerate()
        .filter(|(_, p)| *p == rgb)
        .map(|(i, _)| i as u32 % w)
        .collect();
    let lo = cols.iter().copied().min().unwrap_or(0);
    let hi = cols.iter().copied().max().unwrap_or(0);
    (cols.len(), lo, hi, w)
}

#[test]
fn report_files_and_plots() {
    let dir = report("report-files");
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    for png in [
        "forces_girder.png",
        "forces_tank.png",
        "lift_girder.png",
        "levels.png",
        "displacement_girder.png",
        "rotation_girder.png",
    ] {
        assert!(md.contains(&format!("]({png})")), "{png} not in report.md");
        let bytes = std::fs::read(dir.join(png)).unwrap();
        assert!(bytes.len() > 10_000, "{png}: {} bytes", bytes.len());
    }
    // The filtered F_x (0, 60, 200) of the girder spans the time axis: the history covers
    // [0, 2] s, which the x axis spans exactly (no margin), so its pixels reach from the left
    // to the right end of the plotting area (over 80 % of the 900 px width).
    let (n, lo, hi, w) = colour_span(
        &std::fs::read(dir.join("forces_girder.png")).unwrap(),
        [0, 60, 200],
    );
    eprintln!("report: filtered F_x pixels {n}, columns {lo}..{hi} of {w}");
    assert!(
        n > 1000 && (hi - lo) as f64 > 0.8 * w as f64,
        "{n} {lo} {hi}"
    );
    // The x displacement (the palette's first colour) rises from 0 at t = 1 s to 2 m at
    // t = 2 s; before, it is 0 under the z displacement drawn over it. Its pixels start where
    // t = 1 s is, the middle of the plotting area (columns 91..885 of the forces plot above),
    // and reach its right end.
    let (n, lo, hi, w) = colour_span(
        &std::fs::read(dir.join("displacement_girder.png")).unwrap(),
        [0, 60, 200],
    );
    eprintln!("report: x displacement pixels {n}, columns {lo}..{hi} of {w}");
    assert!(
        n > 300 && (480..=500).contains(&lo) && hi as f64 > 0.95 * w as f64,
        "{n} {lo} {hi}"
    );
    for needle in [
        "Motion verdict",
        "| girder | 2 | 2 | 0.5000 | 2 | 1 | left |",
        "Wash-out verdict",
        "washed out — girder by sliding at t = 0.5898 s",
        "JRA drag",
        "FEMA P-646 surge",
        "0000000000001234",
        "| simulate wall time [s] | 12.50 |",
        "cutoff_hz: 15",
    ] {
        assert!(md.contains(needle), "report.md lacks {needle:?}");
    }
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    assert_eq!(html.matches("<img ").count(), 6);
    assert_eq!(html.matches("src=\"data:image/png;base64,").count(), 6);
    assert!(
        !html.contains("http:") && !html.contains("https:"),
        "network reference"
    );
}

fn chromium() -> Option<&'static str> {
    ["chromium", "chromium-browser", "google-chrome"]
        .into_iter()
        .find(|c| {
            Command::new(c)
                .arg("--version")
                .output()
                .is_ok_and(|o| o.status.success())
        })
}

/// Load `html` in headless Chromium; the `data-images` marker "loaded/total" set on load.
fn loaded_images(browser: &str, html: &str, tag: &str) -> String {
    let dir = common::temp_dir(tag);
    let script = "<script>window.addEventListener('load', () => { const i = Array.from(document.images); \
document.body.setAttribute('data-images', i.filter(x => x.complete && x.naturalWidth > 0).length + '/' + i.length); });</script></body>";
    let page = dir.join("check.html");
    std::fs::write(&page, html.replace("</body>", script)).unwrap();
    let o = Command::new(browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--virtual-time-budget=10000",
        ])
        .arg(format!("--user-data-dir={}", dir.join("profile").display()))
        .arg("--dump-dom")
        .arg(format!("file://{}", page.display()))
        .output()
        .unwrap();
    let dom = String::from_utf8_lossy(&o.stdout);
    let marker = dom
        .split("data-images=\"")
        .nth(1)
        .and_then(|s| s.split('"').next())
        .unwrap_or_else(|| {
            panic!(
                "no marker in the DOM: {}",
                String::from_utf8_lossy(&o.stderr)
            )
        });
    marker.to_string()
}

#[test]
fn every_image_loads_in_headless_chromium() {
    let browser = chromium().unwrap_or_else(|| {
        panic!(
            "no chromium to render report.html: install it (`apt-get install -y chromium`, as \
             .ci/run does)"
        )
    });
    let dir = report("report-chromium");
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    let loaded = loaded_images(browser, &html, "report-chromium-page");
    eprintln!("report: {browser} loaded {loaded} images of report.html");
    assert_eq!(loaded, "6/6");
    // The check sees a broken image: one data URI cut short.
    let broken = html.replacen("base64,iVBOR", "base64,AAAA", 1);
    assert_eq!(
        loaded_images(browser, &broken, "report-chromium-broken"),
        "5/6"
    );
}

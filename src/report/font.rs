//! The plots' font, embedded in the binary: DejaVu Sans (licence in `fonts/LICENSE`), so that
//! no system font is needed. Registered with plotters once, as "sans-serif".

use std::sync::OnceLock;

static DEJAVU_SANS: &[u8] = include_bytes!("fonts/DejaVuSans.ttf");

/// The family name plots ask for.
pub const FAMILY: &str = "sans-serif";

/// Register the embedded font (idempotent); an error only if the embedded file is not a font.
pub fn ensure() -> Result<(), String> {
    static DONE: OnceLock<Result<(), String>> = OnceLock::new();
    DONE.get_or_init(|| {
        plotters::style::register_font(FAMILY, plotters::style::FontStyle::Normal, DEJAVU_SANS)
            .map_err(|_| "the embedded DejaVu Sans is not a usable font".to_string())
    })
    .clone()
}

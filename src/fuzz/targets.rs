//! The fuzz targets: every parser of user input — case YAML, checkpoint file and payload, STL
//! (binary and ASCII, with the mesh checks), the voxelize particle file. Adding one is one entry
//! in [`targets`] with its corpus folder `tests/fuzz/corpus/<name>/`.

use crate::config::{self, model::Case};
use crate::io::checkpoint;
use crate::stages::restart;
use std::path::Path;
use std::sync::OnceLock;

pub struct Target {
    pub name: &'static str,
    /// Parse the input; errors are expected, panics are bugs.
    pub run: fn(&[u8]),
    /// Tokens the mutator inserts.
    pub dictionary: &'static [&'static str],
}

const YAML_TOKENS: &[&str] = &[
    ":",
    ": ",
    "- ",
    "[",
    "]",
    "{",
    "}",
    ",",
    "\n",
    "\n  ",
    "  ",
    "#",
    "&a ",
    "*a",
    "<<: *a",
    "!!str ",
    "'",
    "\"",
    "|\n",
    ">\n",
    "---\n",
    "...\n",
    "~",
    "null",
    "true",
    "1e308",
    "-1e308",
    "nan",
    ".inf",
    "-.inf",
    "0x1F",
    "1_000",
    "18446744073709551616",
    "-0",
    "1 m",
    "\t",
    "\u{feff}",
    "dimension: 3\n",
    "walls:\n  - plane: { point: [0, 0], normal: [0, 1] }\n",
    "simulate:\n  end_time: 1\n",
    "gauges:\n",
    "checkpoint: { every_time: 0.1 }",
];

const BINARY_TOKENS: &[&str] = &[
    "WASHCKPT",
    "\u{1}\0\0\0",
    "\u{5}\0\0\0\0\0\0\x000.1.0",
    "\0\0\0\0",
];

/// The case the payload of the checkpoint targets belongs to (its tables' columns).
fn case() -> &'static Case {
    static CASE: OnceLock<Case> = OnceLock::new();
    CASE.get_or_init(|| {
        let text = include_str!("../../cases/hydrostatic_2d.yaml");
        config::load_case_text(text, Path::new("cases/hydrostatic_2d.yaml"), &[])
            .expect("cases/hydrostatic_2d.yaml loads")
    })
}

fn config_case(bytes: &[u8]) {
    if let Ok(text) = std::str::from_utf8(bytes) {
        let _ = config::load_case_text(text, Path::new("fuzz.yaml"), &[]);
    }
}

fn payload(bytes: &[u8], dimension: u32) {
    let _ = match dimension {
        2 => restart::decode::<2>(bytes, case()).map(drop),
        _ => restart::decode::<3>(bytes, case()).map(drop),
    };
}

fn checkpoint_file(bytes: &[u8]) {
    if let Ok((header, body)) = checkpoint::decode(bytes) {
        payload(body, header.dimension);
    }
}

fn checkpoint_payload(bytes: &[u8]) {
    payload(bytes, 2);
    payload(bytes, 3);
}

const STL_TOKENS: &[&str] = &[
    "solid ",
    "facet normal 0 0 1\n",
    "outer loop\n",
    "vertex 0 0 0\n",
    "vertex 1e38 -1e38 nan\n",
    "endloop\n",
    "endfacet\n",
    "endsolid\n",
    "\u{1}\0\0\0",
    "\u{ff}\u{ff}\u{ff}\u{7f}",
    "\0\0\u{80}\u{7f}",
];

fn stl_mesh(bytes: &[u8]) {
    if let Ok(mesh) = crate::geometry::stl::parse(bytes) {
        let _ = crate::geometry::MeshSolid::from_mesh(mesh, Path::new("fuzz.stl"), "m");
    }
}

fn particles_file(bytes: &[u8]) {
    let _ = crate::io::particles_file::decode::<2>(bytes);
    let _ = crate::io::particles_file::decode::<3>(bytes);
}

/// Every target, by name.
pub fn targets() -> Vec<Target> {
    vec![
        Target {
            name: "config",
            run: config_case,
            dictionary: YAML_TOKENS,
        },
        Target {
            name: "checkpoint_file",
            run: checkpoint_file,
            dictionary: BINARY_TOKENS,
        },
        Target {
            name: "checkpoint_payload",
            run: checkpoint_payload,
            dictionary: BINARY_TOKENS,
        },
        Target {
            name: "stl",
            run: stl_mesh,
            dictionary: STL_TOKENS,
        },
        Target {
            name: "particles_file",
            run: particles_file,
            dictionary: BINARY_TOKENS,
        },
    ]
}

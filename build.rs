//! With the `meshio` feature: link libpython with an rpath, so the binary loads the Python
//! that has meshio rather than another libpython on the machine (DEPENDENCIES.md).

fn main() {
    println!("cargo::rerun-if-changed=build.rs");
    #[cfg(feature = "meshio")]
    pyo3_build_config::add_libpython_rpath_link_args();
}

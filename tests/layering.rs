//! The library's boundary: what an engine gets with `default-features = false`, and which
//! modules may use which (dependencies point one way). Fails when a forbidden dependency comes
//! back.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Crates only the `glint` program may pull in.
const PROGRAM_ONLY: &[&str] =
    &["clap", "winit", "egui", "egui-winit", "egui-ash-renderer", "indicatif", "env_logger", "anyhow"];

#[test]
fn the_library_alone_depends_on_no_program_crate() {
    let output = Command::new(env!("CARGO"))
        .args(["tree", "--offline", "-p", "glint", "--no-default-features", "-e", "normal", "--prefix", "none"])
        .args(["--format", "{p}"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("run cargo tree");
    assert!(output.status.success(), "cargo tree failed: {}", String::from_utf8_lossy(&output.stderr));
    let tree = String::from_utf8_lossy(&output.stdout);
    let crates: Vec<&str> = tree.lines().filter_map(|l| l.split_whitespace().next()).collect();
    assert!(crates.contains(&"ash") && crates.contains(&"gltf"), "unexpected tree:\n{tree}");
    let leaked: Vec<&&str> = PROGRAM_ONLY.iter().filter(|c| crates.contains(c)).collect();
    assert!(leaked.is_empty(), "the library without default features depends on {leaked:?}");
}

fn rust_files(dir: &Path) -> Vec<PathBuf> {
    let mut files = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())).flatten() {
        let path = entry.path();
        if path.is_dir() {
            files.extend(rust_files(&path));
        } else if path.extension().is_some_and(|e| e == "rs") {
            files.push(path);
        }
    }
    files
}

#[test]
fn modules_depend_one_way() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    // (module, what it must not name): gpu knows no PBR and no scene; scene and the oracle know
    // no Vulkan; the command line and the viewer share `app` and never import each other.
    let rules: &[(&str, &[&str])] = &[
        ("gpu", &["crate::render", "crate::scene", "glint::"]),
        ("scene", &["ash::", "crate::gpu", "crate::render"]),
        ("reference", &["ash::", "crate::gpu", "crate::render"]),
        ("app", &["crate::cli", "crate::viewer"]),
        ("cli", &["crate::viewer"]),
        ("viewer", &["crate::cli"]),
    ];
    let mut violations = Vec::new();
    for (module, forbidden) in rules {
        let files = rust_files(&src.join(module));
        assert!(!files.is_empty(), "src/{module} has no Rust files");
        for file in files {
            let text = std::fs::read_to_string(&file).unwrap();
            for (n, line) in text.lines().enumerate() {
                let code = line.split("//").next().unwrap_or_default();
                for name in forbidden.iter().filter(|name| code.contains(*name)) {
                    violations.push(format!("{}:{}: uses {name}", file.display(), n + 1));
                }
            }
        }
    }
    assert!(violations.is_empty(), "dependencies against the layering:\n{}", violations.join("\n"));
}

//! The pipeline cache kept between runs: a render leaves a file whose header is the Vulkan
//! pipeline-cache header (§10.7.4) of this driver, a second render reads it, and a damaged
//! file is refused with a warning naming it while the render goes on (validation clean).

mod common;

use std::path::PathBuf;

fn render(cache: &str, out: &str) -> std::process::Output {
    let dir = common::artefact_dir("pipeline-cache");
    common::glint_command(cache)
        .env("GLINT_LOG", "info")
        .args(["render", "--size", "64x48", "--msaa", "1", "-o"])
        .arg(dir.join(out))
        .arg(common::assets().join("models/Box/glTF-Binary/Box.glb"))
        .output()
        .expect("run glint")
}

fn cache_file(cache: &str) -> PathBuf {
    let dir = common::artefact_dir(cache).join("glint");
    std::fs::read_dir(&dir)
        .expect("the cache directory")
        .map(|e| e.unwrap().path())
        .find(|p| p.file_name().unwrap().to_string_lossy().starts_with("pipelines-"))
        .expect("a pipeline cache file")
}

#[test]
fn a_render_stores_the_pipeline_cache_reads_it_back_and_survives_a_damaged_one() {
    let cache = "pipeline-cache-home";
    let _ = std::fs::remove_dir_all(common::artefact_dir(cache));
    let first = render(cache, "first.png");
    assert!(first.status.success(), "{}", String::from_utf8_lossy(&first.stderr));
    let file = cache_file(cache);
    let bytes = std::fs::read(&file).unwrap();
    let word = |i: usize| u32::from_le_bytes(bytes[4 * i..4 * i + 4].try_into().unwrap());
    assert!(bytes.len() >= 32 && word(0) == 32 && word(1) == 1, "not a pipeline cache header: {:?}", &bytes[..8]);
    let uuid: String = bytes[16..32].iter().map(|b| format!("{b:02x}")).collect();
    let name = file.file_name().unwrap().to_string_lossy().into_owned();
    assert!(name.starts_with(&format!("pipelines-{uuid}-")), "{name} is not keyed by the driver's UUID {uuid}");

    let second = render(cache, "second.png");
    let log = String::from_utf8_lossy(&second.stderr);
    assert!(second.status.success() && log.contains("pipeline cache read"), "{log}");

    std::fs::write(&file, b"not a pipeline cache at all, but long enough to have a header").unwrap();
    let damaged = render(cache, "damaged.png");
    let log = String::from_utf8_lossy(&damaged.stderr);
    assert!(damaged.status.success(), "{log}");
    assert!(log.contains(&name) && log.contains("not a usable pipeline cache"), "{log}");
    assert_eq!(
        common::rgb(&common::artefact_dir("pipeline-cache").join("damaged.png")),
        common::rgb(&common::artefact_dir("pipeline-cache").join("first.png"))
    );
}

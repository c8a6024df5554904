//! The decoded-image cache kept between runs: a render of a textured model stores its image, a
//! second render reads it instead of decoding and draws the same pixels, and a corrupt entry is
//! refused with a warning naming it, decoded again and rewritten (validation clean throughout).

mod common;

use std::path::PathBuf;

const CACHE: &str = "image-cache-home";

fn render(out: &str) -> (String, (u32, u32, Vec<u8>)) {
    let dir = common::artefact_dir("image-cache");
    let output = dir.join(out);
    let run = common::glint_command(CACHE)
        .env("GLINT_LOG", "debug")
        .args(["render", "--size", "64x48", "--msaa", "1", "--orbit", "30,20,2.5", "-o"])
        .arg(&output)
        .arg(common::assets().join("models/BoxTextured/glTF-Binary/BoxTextured.glb"))
        .output()
        .expect("run glint");
    let log = String::from_utf8_lossy(&run.stderr).into_owned();
    assert!(run.status.success(), "{log}");
    (log, common::rgb(&output))
}

fn entries() -> Vec<PathBuf> {
    let dir = common::artefact_dir(CACHE).join("glint/images");
    std::fs::read_dir(&dir).map_or(vec![], |d| d.map(|e| e.unwrap().path()).collect())
}

#[test]
fn a_second_render_reads_the_decoded_image_and_a_corrupt_entry_is_decoded_again() {
    let _ = std::fs::remove_dir_all(common::artefact_dir(CACHE));
    let (log, decoded) = render("decoded.png");
    assert!(!log.contains("read from the image cache"), "an empty cache served an image:\n{log}");
    let stored = entries();
    assert_eq!(stored.len(), 1, "BoxTextured has one image: {stored:?}");
    // A 256² RGBA8 image behind the 40-byte header.
    assert_eq!(std::fs::metadata(&stored[0]).unwrap().len(), 40 + 256 * 256 * 4);

    let (log, cached) = render("cached.png");
    assert!(log.contains("read from the image cache"), "the second render decoded again:\n{log}");
    assert!(cached == decoded, "the cached image drew other pixels than the decoded one");

    let mut bytes = std::fs::read(&stored[0]).unwrap();
    let middle = bytes.len() / 2;
    bytes[middle] ^= 0x10;
    std::fs::write(&stored[0], &bytes).unwrap();
    let (log, redecoded) = render("redecoded.png");
    let name = stored[0].display().to_string();
    assert!(log.contains(&name) && log.contains("corrupt cached image"), "no warning names the entry:\n{log}");
    assert!(!log.contains("read from the image cache"), "a corrupt entry was used:\n{log}");
    assert!(redecoded == decoded, "the image decoded again drew other pixels");
    let (log, _) = render("rewritten.png");
    assert!(log.contains("read from the image cache"), "the rewritten entry did not serve:\n{log}");
}

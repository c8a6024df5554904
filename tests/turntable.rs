//! `render --orbit-steps N`: N images from one load, each the image `render --orbit` draws at
//! its angle (byte for byte), and the frames really turn.

mod common;

#[test]
fn a_turntable_writes_each_orbit_angle_as_a_separate_render_would() {
    let dir = common::artefact_dir("turntable");
    let model = common::assets().join("models/BoxTextured/glTF-Binary/BoxTextured.glb");
    let base = ["--size", "96x64", "--env", "studio", "--msaa", "1"];
    let out = common::glint_command("turntable-cache")
        .arg("render")
        .arg(&model)
        .args(base)
        .args(["--orbit", "20,70,4", "--orbit-steps", "4", "-o"])
        .arg(dir.join("turn.png"))
        .output()
        .expect("run glint");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let mut images = Vec::new();
    for k in 0..4 {
        let theta = 20 + 90 * k;
        let single = dir.join(format!("single-{theta}.png"));
        let out = common::glint_command("turntable-cache")
            .arg("render")
            .arg(&model)
            .args(base)
            .args(["--orbit", &format!("{theta},70,4"), "-o"])
            .arg(&single)
            .output()
            .expect("run glint");
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let step = common::rgb(&dir.join(format!("turn-{k:03}.png")));
        assert_eq!(step, common::rgb(&single), "step {k} differs from --orbit {theta},70,4");
        images.push(step.2);
    }
    assert!(!dir.join("turn-004.png").exists() && !dir.join("turn.png").exists());
    for k in 1..4 {
        assert_ne!(images[k], images[0], "step {k} shows what step 0 shows");
    }
}

//! `glint bench --stats` reports the pixels the scene covers (for its per-megapixel figure):
//! the count must equal the covered pixels of `glint render --background transparent` of the
//! same view, counted here from the PNG's alpha, and the figure must be the frame time over it.
//! Its report of what the last frame recomputed is the timed frames'.

mod common;

#[test]
fn bench_counts_the_covered_pixels_render_shows() {
    let dir = common::artefact_dir("bench-coverage");
    let model = common::assets().join("models/Duck/glTF/Duck.gltf");
    let view = ["--size", "96x64", "--orbit", "30,70,3.5"];
    let out = common::glint_command("bench-coverage-cache")
        .args(["bench", "--frames", "2", "--stats", "--background", "0.2,0.2,0.2"])
        .args(view)
        .arg(&model)
        .output()
        .expect("run glint");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let stdout = String::from_utf8_lossy(&out.stdout);
    let json: serde_json::Value =
        serde_json::from_str(stdout.lines().find(|l| l.starts_with('{')).expect("a JSON line")).expect("JSON");
    let covered = json["covered_pixels"].as_u64().expect("covered_pixels");

    let png = dir.join("transparent.png");
    let out = common::glint_command("bench-coverage-cache")
        .args(["render", "-o", png.to_str().unwrap()])
        .args(view)
        .args(["--background", "transparent"])
        .arg(&model)
        .output()
        .expect("run glint");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let image = image::open(&png).unwrap().to_rgba8();
    let counted = image.pixels().filter(|p| p.0[3] > 0).count() as u64;
    assert!(counted > 500 && counted < 96 * 64, "the duck covers {counted} px");
    assert_eq!(covered, counted, "bench's covered pixels");
    let per_mpx = json["ms_per_mpx"].as_f64().expect("ms_per_mpx");
    let frame = json["frame_ms"].as_f64().unwrap();
    assert!((per_mpx - frame / (covered as f64 / 1e6)).abs() < 1e-2 * per_mpx.max(1.0), "{json}");
}

#[test]
fn bench_reports_what_its_last_timed_frame_recomputed() {
    // The coverage frame drawn after the timed ones finds the shadow maps and the occlusion
    // cached: the report must be the timed frames', which --shadow-refresh and --ssao-refresh
    // make recompute both.
    let model = common::assets().join("models/Box/glTF-Binary/Box.glb");
    let bench = |refresh: &[&str]| {
        let out = common::glint_command("bench-coverage-cache")
            .args(["bench", "--frames", "2", "--size", "64x64", "--no-lights", "--light", "dir:0,-1,-1:3"])
            .args(refresh)
            .arg(&model)
            .output()
            .expect("run glint");
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
        let value = |label: &str| {
            let line = stdout.lines().find(|l| l.trim_start().starts_with(label)).expect(label);
            line.trim_start()[label.len()..].split_whitespace().next().unwrap().to_string()
        };
        (value("shadow layers"), value("ambient occlusion"))
    };
    let (layers, ssao) = bench(&["--shadow-refresh", "--ssao-refresh"]);
    assert!(layers.parse::<u32>().unwrap() > 0 && ssao == "computed", "refreshed: {layers} layers, {ssao}");
    let (layers, ssao) = bench(&[]);
    assert!(layers == "0" && ssao == "cached", "still: {layers} layers, {ssao}");
}

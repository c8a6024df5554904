//! `glint batch`: a 20-job manifest draws byte for byte what 20 separate `glint render` runs
//! draw (also with two workers); the shards 1/4 … 4/4 together run every job once; a mismatch
//! with an expected image fails only its job and shows in the JUnit report; a job whose scene
//! is missing is reported while the others render.

mod common;

use std::path::{Path, PathBuf};

fn glint(args: &[&str]) -> std::process::Output {
    common::glint_command("batch-cache").args(args).output().expect("run glint")
}

fn model(relative: &str) -> String {
    common::assets().join("models").join(relative).display().to_string()
}

/// 20 jobs over five models: a turned environment, MSAA with another tone curve, ambient
/// occlusion off under a shadowed light, no environment, an animation pose, and a scene with
/// its own shadowed lights.
fn twenty_jobs(dir: &Path) -> Vec<(String, Vec<String>)> {
    let models = [
        model("Duck/glTF/Duck.gltf"),
        model("BoxTextured/glTF-Binary/BoxTextured.glb"),
        model("Fox/glTF/Fox.gltf"),
        model("Avocado/glTF/Avocado.gltf"),
        model("LightsPunctualLamp/glTF/LightsPunctualLamp.gltf"),
    ];
    let variants: [&[&str]; 4] = [
        &["--env-rotation", "90"],
        &["--msaa", "4", "--tonemap", "agx"],
        &["--no-ssao", "--light", "dir:-0.5,-1,-0.3:3"],
        &["--env", "none", "--exposure", "1.5"],
    ];
    let mut jobs = Vec::new();
    for (m, scene) in models.iter().enumerate() {
        for (v, options) in variants.iter().enumerate() {
            let output = dir.join(format!("job-{m}-{v}.png")).display().to_string();
            let mut args = vec![scene.clone(), "-o".into(), output.clone(), "--size".into(), "96x64".into()];
            args.extend(options.iter().map(|s| s.to_string()));
            if m == 2 {
                args.extend(["--time".into(), "0.4".into()]);
            }
            jobs.push((output, args));
        }
    }
    jobs
}

/// A manifest job from `glint render` arguments (scene, -o, output, then --key value pairs).
fn manifest_job(args: &[String]) -> serde_json::Value {
    let mut job = serde_json::Map::new();
    job.insert("scene".into(), args[0].clone().into());
    job.insert("output".into(), args[2].clone().into());
    let mut i = 3;
    while i < args.len() {
        let key = args[i].trim_start_matches("--").to_string();
        match args.get(i + 1).filter(|v| !v.starts_with("--")) {
            Some(value) => {
                job.insert(key, value.clone().into());
                i += 2;
            }
            None => {
                job.insert(key, true.into());
                i += 1;
            }
        }
    }
    serde_json::Value::Object(job)
}

fn write_manifest(path: &Path, jobs: Vec<serde_json::Value>) {
    let manifest = serde_json::json!({ "defaults": { "env": "studio" }, "jobs": jobs });
    std::fs::write(path, serde_json::to_string_pretty(&manifest).unwrap()).unwrap();
}

fn report_indices(path: &Path) -> Vec<u64> {
    let report: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    report["jobs"].as_array().unwrap().iter().map(|j| j["index"].as_u64().unwrap()).collect()
}

#[test]
fn a_batch_draws_what_separate_renders_draw_and_its_shards_cover_it_once() {
    let dir = common::artefact_dir("batch");
    let separate_dir = dir.join("separate");
    std::fs::create_dir_all(&separate_dir).unwrap();
    let jobs = twenty_jobs(&dir);
    let manifest = dir.join("twenty.json");
    write_manifest(&manifest, jobs.iter().map(|(_, args)| manifest_job(args)).collect());

    for workers in ["1", "2"] {
        let out = glint(&["batch", manifest.to_str().unwrap(), "--jobs", workers]);
        assert!(out.status.success(), "--jobs {workers}: {}", String::from_utf8_lossy(&out.stderr));
        for (k, (output, args)) in jobs.iter().enumerate() {
            let separate = separate_dir.join(format!("{k}.png"));
            if workers == "1" {
                let mut render: Vec<String> = vec!["render".into()];
                render.extend(args.iter().cloned());
                render[3] = separate.display().to_string();
                // The manifest's default environment, unless the job names its own.
                if !args.iter().any(|a| a == "--env") {
                    render.extend(["--env".into(), "studio".into()]);
                }
                let refs: Vec<&str> = render.iter().map(String::as_str).collect();
                let out = glint(&refs);
                assert!(out.status.success(), "render {k}: {}", String::from_utf8_lossy(&out.stderr));
            }
            assert_eq!(
                common::rgb(Path::new(output)),
                common::rgb(&separate),
                "job {k} (--jobs {workers}) differs from `glint render {}`",
                args.join(" ")
            );
        }
    }

    let mut seen = Vec::new();
    for i in 1..=4 {
        let report = dir.join(format!("shard-{i}.json"));
        let shard = format!("{i}/4");
        let out =
            glint(&["batch", manifest.to_str().unwrap(), "--shard", &shard, "--report", report.to_str().unwrap()]);
        assert!(out.status.success(), "shard {shard}: {}", String::from_utf8_lossy(&out.stderr));
        let indices = report_indices(&report);
        assert_eq!(indices.len(), 5, "shard {shard}: {indices:?}");
        seen.extend(indices);
    }
    seen.sort();
    assert_eq!(seen, (0..20).collect::<Vec<u64>>(), "the shards together");
}

#[test]
fn a_mismatch_fails_only_its_job_and_a_missing_scene_does_not_stop_the_rest() {
    let dir = common::artefact_dir("batch-verdicts");
    let duck = model("Duck/glTF/Duck.gltf");
    let box_model = model("BoxTextured/glTF-Binary/BoxTextured.glb");
    let golden = dir.join("duck-golden.png");
    let out = glint(&["render", &duck, "-o", golden.to_str().unwrap(), "--size", "96x64"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let path = |name: &str| -> String { dir.join(name).display().to_string() };
    let jobs = vec![
        serde_json::json!({"name": "duck matches", "scene": duck, "output": path("duck.png"), "size": "96x64",
                            "expected": golden.display().to_string()}),
        serde_json::json!({"name": "box is not a duck", "scene": box_model, "output": path("box.png"), "size": "96x64",
                            "expected": golden.display().to_string(), "threshold": 0.05}),
        serde_json::json!({"name": "no such scene", "scene": path("missing.gltf"), "output": path("missing.png")}),
        serde_json::json!({"name": "box renders", "scene": box_model, "output": path("box2.png"), "size": "96x64"}),
    ];
    let manifest = dir.join("verdicts.json");
    write_manifest(&manifest, jobs);
    let (report, junit) = (dir.join("report.json"), dir.join("report.xml"));
    let out = glint(&[
        "batch",
        manifest.to_str().unwrap(),
        "--report",
        report.to_str().unwrap(),
        "--junit",
        junit.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(1), "{}", String::from_utf8_lossy(&out.stdout));
    let report: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&report).unwrap()).unwrap();
    let statuses: Vec<&str> =
        report["jobs"].as_array().unwrap().iter().map(|j| j["status"].as_str().unwrap()).collect();
    assert_eq!(statuses, ["passed", "failed", "error", "rendered"], "{report}");
    let failed = &report["jobs"][1];
    assert!(failed["flip"].as_f64().unwrap() > 0.05 && failed["value"] == failed["flip"], "{failed}");
    assert!(PathBuf::from(failed["diff"].as_str().unwrap()).is_file(), "the heat map of the failed job");
    assert!(report["jobs"][2]["message"].as_str().unwrap().contains("missing.gltf"), "{report}");
    assert!(dir.join("box2.png").is_file() && dir.join("duck.png").is_file());
    let xml = std::fs::read_to_string(&junit).unwrap();
    assert!(xml.contains("tests=\"4\" failures=\"1\" errors=\"1\""), "{xml}");
    let failure_case = xml.split("<testcase").find(|c| c.contains("<failure")).expect("a failure");
    assert!(failure_case.contains("name=\"box is not a duck\""), "{xml}");
    assert_eq!(xml.matches("<failure").count(), 1, "{xml}");
}

#[test]
fn a_skinned_scene_drawn_unposed_after_a_posed_job_draws_as_render_does() {
    let dir = common::artefact_dir("batch-pose");
    let fox = model("SimpleSkin/glTF/SimpleSkin.gltf");
    let path = |name: &str| -> String { dir.join(name).display().to_string() };
    let jobs = vec![
        serde_json::json!({"scene": fox, "output": path("posed.png"), "size": "96x64", "time": 0.4}),
        serde_json::json!({"scene": fox, "output": path("unposed.png"), "size": "96x64"}),
    ];
    let manifest = dir.join("pose.json");
    write_manifest(&manifest, jobs);
    let out = glint(&["batch", manifest.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let single = dir.join("single.png");
    let out = glint(&["render", &fox, "-o", single.to_str().unwrap(), "--size", "96x64", "--env", "studio"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(common::rgb(&dir.join("unposed.png")), common::rgb(&single), "the unposed job after a posed one");
    assert_ne!(common::rgb(&dir.join("posed.png")), common::rgb(&single), "the posed job is posed");
}

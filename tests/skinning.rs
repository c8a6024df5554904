//! GPU skinning and morphing (`shaders/deform.comp`) against the f64 oracle
//! (`glint::reference::skinning`) on the same accessors: the posed vertex positions the
//! forward pass rasterized, read back, for SimpleSkin and Fox at three times of every
//! animation, MorphPrimitivesTest at its default weights, and the benchmark's morph-stress
//! sphere with 16 targets (6.4 MB of deltas: an upload streamed in chunks) at three times.
//! Limit: 1e-4 × the scene's size.

mod common;

use glam::DMat4;
use glint::reference::skinning::deform_positions;
use glint::scene::gltf::load;
use glint::{Camera, FrameSettings, OffscreenTarget, Renderer};

#[test]
fn gpu_deformation_matches_the_f64_oracle() {
    let assets = common::assets();
    let device = common::gpu();
    let mut renderer = Renderer::new(&device).expect("renderer");
    let target = OffscreenTarget::new(&device, 32, 32).expect("target");
    let settings = FrameSettings { msaa: 1, ..Default::default() };
    let models = [
        "SimpleSkin/glTF/SimpleSkin.gltf",
        "Fox/glTF-Binary/Fox.glb",
        "MorphPrimitivesTest/glTF-Binary/MorphPrimitivesTest.glb",
    ];
    let mut scenes: Vec<(&str, glint::Scene)> = models
        .iter()
        .map(|&model| (model, load(&assets.join("models").join(model)).unwrap_or_else(|e| panic!("{e}")).scene))
        .collect();
    scenes.push(("morph stress, 16 targets", glint::scene::demo::morph_stress(16)));
    let mut cases = 0;
    for (model, scene) in scenes {
        let mut gpu = renderer.upload(&scene).expect("upload");
        let size = scene.bounds().size().length() as f64;
        let instances = gpu.deformed_instances();
        assert!(!instances.is_empty(), "{model} has deformed draws");
        let mut poses: Vec<Option<(usize, f32)>> = vec![None];
        for (a, animation) in scene.animations.iter().enumerate() {
            let d = animation.duration();
            poses.extend([0.13 * d, 0.5 * d, 0.91 * d].map(|t| Some((a, t))));
        }
        for pose in poses {
            gpu.pose(pose);
            let camera = Camera::look_at(glam::Vec3::new(0.0, 0.0, 5.0), glam::Vec3::ZERO, 0.8);
            renderer.render(&gpu, &camera, &[], &settings, &target.target()).expect("render");
            renderer.finish().expect("finish");
            let cpu_pose = scene.rig.pose(pose.map(|(a, t)| (&scene.animations[a], t)));
            let mut worst = 0.0f64;
            for (k, &instance) in instances.iter().enumerate() {
                let mesh = &scene.meshes[scene.instances[instance].mesh];
                let joints: Option<Vec<DMat4>> = scene.rig.instance_skins[instance]
                    .map(|s| cpu_pose.joint_matrices[s].iter().map(|m| m.as_dmat4()).collect());
                let mut weights: Vec<f64> = cpu_pose.weights[instance].iter().map(|w| *w as f64).collect();
                weights.resize(mesh.targets.len(), 0.0);
                let expected = deform_positions(mesh, joints.as_deref(), &weights);
                let got = gpu.read_back_deformed_positions(k).expect("read back");
                assert_eq!(got.len(), expected.len(), "{model}: vertex count");
                for (g, e) in got.iter().zip(&expected) {
                    worst = worst.max((g.as_dvec3() - *e).length());
                }
            }
            println!("{model} {pose:?}: max |GPU − f64| {worst:.2e} (scene size {size:.3}, limit {:.2e})", 1e-4 * size);
            assert!(worst <= 1e-4 * size, "{model} at {pose:?}: max error {worst:.3e} > 1e-4 × {size:.3}");
            cases += 1;
        }
    }
    // SimpleSkin: rest + 3; Fox: rest + 3 × 3 animations; MorphPrimitivesTest: rest; the
    // morph-stress sphere: rest + 3.
    assert_eq!(cases, 1 + 3 + 1 + 9 + 1 + 1 + 3);
    common::assert_validation_clean(&device);
}

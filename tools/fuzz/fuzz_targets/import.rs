//! The glTF importer (`scene::gltf::load_slice`) on arbitrary bytes: .glb, or .gltf JSON with
//! embedded (data: URI) buffers. Any panic that escapes the importer, any hang or any memory
//! blow-up is a bug; import errors are the expected outcome for most inputs.

#![no_main]

use std::path::Path;
use std::sync::Once;

use libfuzzer_sys::fuzz_target;

static HOOK: Once = Once::new();

fuzz_target!(|data: &[u8]| {
    // libfuzzer-sys aborts on every panic, including those the importer's guard catches from
    // its dependencies and turns into errors; only escaping panics are crashes.
    HOOK.call_once(|| {
        std::panic::set_hook(Box::new(|info| {
            if !glint::scene::gltf::guard::is_active() {
                eprintln!("{info}");
                std::process::abort();
            }
        }))
    });
    // No base directory: relative URIs must not reach the fuzzer's working directory.
    let _ = glint::scene::gltf::load_slice(data, None, Path::new("fuzz-input"));
});

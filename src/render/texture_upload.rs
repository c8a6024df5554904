//! A scene's images uploaded side by side: one worker per core, each taking the next image and
//! making every GPU copy of it (`upload_image`), then letting its decoded texels go.
//!
//! One image's upload is a chain of single-threaded steps (packing into staging, waiting for the
//! GPU's copies, mip generation), so uploading one image after another left a core idle most of
//! the time; with two workers one writes texels while the other's mips are made.

use std::borrow::Cow;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

use super::mipmaps::MipGenerator;
use super::textures::{upload_image, SceneImages};
use crate::gpu::{Device, Image, Result};
use crate::scene::texture::ImageData;
use crate::scene::Image as SceneImage;

/// At most this many images upload at once: each holds two staging chunks of its texels
/// (`stream_upload`), and the device's one queue runs their copies and mips one after another
/// anyway.
const MAX_WORKERS: usize = 4;

/// The GPU copies one scene image needs: (sRGB, channels read) for each.
pub(crate) struct ImageJob {
    pub image: usize,
    pub copies: Vec<(bool, u8)>,
}

/// One GPU copy made: the image, the channels it holds, and a warning when it was downscaled.
pub(crate) type Uploaded = (Image, u8, Option<String>);

/// Uploads every copy of every job's image. Returns, per job and in its order, what
/// `upload_image` made, or `None` for a job whose image index is out of range. With
/// `SceneImages::Consumed` each image's texels are freed once its last copy exists.
pub(crate) fn upload_images(
    device: &Arc<Device>,
    images: SceneImages<'_>,
    jobs: &[ImageJob],
    mipgen: &(dyn Fn() -> Result<Arc<MipGenerator>> + Sync),
) -> Result<Vec<Option<Vec<Uploaded>>>> {
    // Each job owns its source (moved out of a consumed scene, so that dropping it frees the
    // texels) or borrows it.
    let sources: Vec<Mutex<Option<Cow<'_, SceneImage>>>> = match images {
        SceneImages::Borrowed(all) => {
            jobs.iter().map(|job| Mutex::new(all.get(job.image).map(Cow::Borrowed))).collect()
        }
        SceneImages::Consumed(all) => jobs
            .iter()
            .map(|job| {
                let taken = all.get_mut(job.image).map(|image| {
                    let data = std::mem::replace(&mut image.data, ImageData::Rgba8(Vec::new()));
                    Cow::Owned(SceneImage { data, ..image.clone() })
                });
                Mutex::new(taken)
            })
            .collect(),
    };
    let next = AtomicUsize::new(0);
    let failed = AtomicBool::new(false);
    let work = || -> Result<Vec<(usize, Vec<Uploaded>)>> {
        let mut done = Vec::new();
        loop {
            if failed.load(Ordering::Relaxed) {
                return Ok(done); // another worker's error ends the upload
            }
            let index = next.fetch_add(1, Ordering::Relaxed);
            let Some(job) = jobs.get(index) else { return Ok(done) };
            let source = sources[index].lock().unwrap_or_else(|poisoned| poisoned.into_inner()).take();
            let Some(source) = source else { continue };
            let copies = job
                .copies
                .iter()
                .map(|&(srgb, channels)| upload_image(device, &source, srgb, channels, mipgen))
                .collect::<Result<Vec<_>>>()
                .inspect_err(|_| failed.store(true, Ordering::Relaxed))?;
            drop(source);
            done.push((index, copies));
        }
    };
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let workers = cores.min(MAX_WORKERS).min(jobs.len());
    let finished = if workers <= 1 {
        vec![work()]
    } else {
        std::thread::scope(|scope| {
            let handles: Vec<_> = (0..workers).map(|_| scope.spawn(work)).collect();
            handles
                .into_iter()
                .map(|handle| handle.join().unwrap_or_else(|panic| std::panic::resume_unwind(panic)))
                .collect()
        })
    };
    let mut uploaded: Vec<Option<Vec<Uploaded>>> = (0..jobs.len()).map(|_| None).collect();
    for result in finished {
        for (index, copies) in result? {
            uploaded[index] = Some(copies);
        }
    }
    Ok(uploaded)
}

//! Resources a live scene no longer uses but that frames already recorded may still read: a
//! removed mesh, a replaced material table. They are dropped (into the device's deletion queue)
//! once every frame that could reference them is known to be finished.
//!
//! What is known: `Renderer::record` may be given frame slot `s` only after the GPU finished
//! the frame last recorded with `s`. So an object retired after frame `n` was recorded is free
//! once every slot has either recorded a frame after `n` or never recorded one at or before it.

use std::any::Any;

use crate::gpu::FRAMES_IN_FLIGHT;

#[derive(Default)]
pub(crate) struct Retired {
    /// The number of frames recorded so far (the last frame's number; frames count from 1).
    frames: u64,
    /// Per slot, the number of the last frame recorded with it.
    last_on_slot: [u64; FRAMES_IN_FLIGHT],
    /// (the last frame number that may use it, the owned resource).
    pending: Vec<(u64, Box<dyn Any + Send>)>,
}

impl Retired {
    /// Keeps `object` until no frame recorded so far can be running.
    pub fn retire(&mut self, object: impl Any + Send) {
        if self.frames == 0 {
            return; // no frame ever recorded: nothing can use it
        }
        self.pending.push((self.frames, Box::new(object)));
    }

    /// A frame is being recorded with `slot`: the slot's previous frame has finished. Drops
    /// what no unfinished frame can use.
    pub fn begin_frame(&mut self, slot: usize) {
        self.frames += 1;
        self.last_on_slot[slot] = self.frames;
        // The oldest frame that may still run: the earliest last frame of the other slots.
        let oldest_running = (0..FRAMES_IN_FLIGHT)
            .filter(|&s| s != slot && self.last_on_slot[s] > 0)
            .map(|s| self.last_on_slot[s])
            .min();
        match oldest_running {
            None => self.pending.clear(),
            Some(oldest) => self.pending.retain(|(last_use, _)| *last_use >= oldest),
        }
    }

    pub fn pending(&self) -> usize {
        self.pending.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kept_until_every_frame_that_may_read_it_is_finished() {
        let mut retired = Retired::default();
        retired.retire(1u32); // before any frame: dropped at once
        assert_eq!(retired.pending(), 0);
        retired.begin_frame(0); // frame 1
        retired.begin_frame(1); // frame 2
        retired.retire(2u32); // frames 1 and 2 may read it
        retired.begin_frame(0); // frame 3: frame 1 finished, frame 2 may still run
        assert_eq!(retired.pending(), 1);
        retired.begin_frame(1); // frame 4: frame 2 finished; frame 3 is after the retirement
        assert_eq!(retired.pending(), 0);
        // One slot used over and over: each frame finished before the next.
        retired.retire(3u32);
        for _ in 0..3 {
            retired.begin_frame(1);
        }
        assert_eq!(retired.pending(), 1, "slot 0's frame 3 may still run");
        retired.begin_frame(0);
        assert_eq!(retired.pending(), 0);
    }
}

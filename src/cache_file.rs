//! Writing a cache file so that no reader ever sees part of it: the bytes go to a temporary
//! sibling, which is then renamed over the file. Shared by the IBL bake cache, the decoded-image
//! cache and the pipeline cache.

use std::io::Write;
use std::path::{Path, PathBuf};

/// The extension of a temporary file that `write_atomically` had not renamed yet; one left behind
/// by a writer that was stopped can be removed once old.
pub const TEMPORARY_EXTENSION: &str = "partial";

/// Writes `parts`, one after another, to `file` (creating its directory) through a temporary
/// sibling named by process and thread, since two of either may write the same file at once. On
/// failure the temporary file is removed and `file` is as it was.
pub fn write_atomically(file: &Path, parts: &[&[u8]]) -> std::io::Result<()> {
    if let Some(dir) = file.parent() {
        std::fs::create_dir_all(dir)?;
    }
    let temp = temporary_sibling(file);
    let written =
        std::fs::File::create(&temp).and_then(|mut out| parts.iter().try_for_each(|part| out.write_all(part)));
    if let Err(e) = written.and_then(|()| std::fs::rename(&temp, file)) {
        let _ = std::fs::remove_file(&temp);
        return Err(e);
    }
    Ok(())
}

fn temporary_sibling(file: &Path) -> PathBuf {
    let thread = format!("{:?}", std::thread::current().id()).replace(|c: char| !c.is_ascii_alphanumeric(), "");
    let name = file.file_name().map_or_else(Default::default, |n| n.to_string_lossy().into_owned());
    file.with_file_name(format!("{name}.{}-{thread}.{TEMPORARY_EXTENSION}", std::process::id()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_is_replaced_whole_and_no_temporary_file_stays() {
        let dir = std::env::temp_dir().join(format!("glint-cache-file-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let file = dir.join("nested/entry.bin");
        write_atomically(&file, &[b"head", b"er"]).unwrap();
        write_atomically(&file, &[b"second ", b"version"]).unwrap();
        assert_eq!(std::fs::read(&file).unwrap(), b"second version");
        let names: Vec<_> =
            std::fs::read_dir(file.parent().unwrap()).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert_eq!(names, ["entry.bin"], "a temporary file was left behind");
        // A directory in the file's place: the rename fails, and the temporary file goes too.
        let blocked = dir.join("blocked");
        std::fs::create_dir_all(blocked.join("inside")).unwrap();
        assert!(write_atomically(&blocked, &[b"x"]).is_err());
        let names: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert!(names.iter().all(|n| !n.to_string_lossy().ends_with(".partial")), "{names:?}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}

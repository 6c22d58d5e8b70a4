//! Files the master writes and reads, so that nothing of the user's is lost or mixed:
//!
//! - [`write_atomic`]: a file goes to a temporary file in the same directory and is renamed
//!   into place (with fsync of the file and its directory when it guards something, such as
//!   the parameter file). A failed write leaves the old file intact.
//! - [`RunDir`]: an output folder a run owns. The run writes into a fresh staging folder
//!   beside it (`.<name>.partial-<pid>`), and [`RunDir::commit`] swaps it into place, so a
//!   folder never mixes two runs and an interrupted run leaves the earlier complete result
//!   (plus, after a SIGKILL, the staging folder, marked incomplete by its name). A folder
//!   is replaced only when it is empty or holds the marker file [`MARKER`] of an earlier
//!   run; a second run into the same folder while one is writing is refused (a lock
//!   folder `.<name>.lock` holding the writer's pid; a stale lock of a dead process is
//!   taken over).
//! - [`read_capped`]: a file read with a size cap, so `/dev/zero` or a huge file gives an
//!   error instead of exhausting memory.
//! - [`on_signals_clean_up`]: SIGINT, SIGTERM and SIGHUP remove the temporary folders and
//!   locks registered with [`register_temporary`] (staging folders, unpacked FMUs), then
//!   exit with status 130.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// The file that marks a folder as the complete output of a run of this program.
pub const MARKER: &str = ".arm26-run";

/// Paths removed when the process is interrupted (folders, or lock folders).
static TEMPORARY: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// Registers `path` for removal on SIGINT/SIGTERM/SIGHUP.
pub fn register_temporary(path: &Path) {
    if let Ok(mut t) = TEMPORARY.lock() {
        t.push(path.to_path_buf());
    }
}

/// Forgets `path` (it was removed or committed).
pub fn unregister_temporary(path: &Path) {
    if let Ok(mut t) = TEMPORARY.lock() {
        t.retain(|p| p != path);
    }
}

/// Installs the handler that removes the registered temporary paths on SIGINT, SIGTERM
/// and SIGHUP and exits with status 130. Call once, from `main`.
pub fn on_signals_clean_up() -> Result<(), String> {
    ctrlc::set_handler(|| {
        let paths = TEMPORARY.lock().map(|t| t.clone()).unwrap_or_default();
        for p in paths.iter().rev() {
            let _ = std::fs::remove_dir_all(p);
        }
        eprintln!("arm26: interrupted; temporary files removed, earlier results kept");
        std::process::exit(130);
    })
    .map_err(|e| format!("cannot install the signal handler: {e}"))
}

/// Writes `bytes` to `path` through `.<name>.tmp-<pid>` in the same directory, renamed into
/// place; with `durable`, the file and the directory are synced so that the new content
/// survives a crash. On any failure the old file is intact, the temporary file removed, and
/// the error says so.
pub fn write_atomic(path: &Path, bytes: &[u8], durable: bool) -> Result<(), String> {
    write_atomic_with(path, bytes, durable, |p| std::fs::File::create(p))
}

/// [`write_atomic`] with the temporary file opened by `create` (the tests pass a writer
/// that fails part-way, as a full disk does).
fn write_atomic_with<W: Write + Syncable>(
    path: &Path,
    bytes: &[u8],
    durable: bool,
    create: impl FnOnce(&Path) -> std::io::Result<W>,
) -> Result<(), String> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = path
        .file_name()
        .ok_or_else(|| format!("{}: not a file name", path.display()))?;
    let tmp = dir.join(format!(
        ".{}.tmp-{}",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| -> std::io::Result<()> {
        let mut f = create(&tmp)?;
        f.write_all(bytes)?;
        f.flush()?;
        if durable {
            f.sync()?;
        }
        drop(f);
        std::fs::rename(&tmp, path)?;
        if durable {
            std::fs::File::open(&dir)?.sync_all()?;
        }
        Ok(())
    })();
    result.map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        let kept = if path.exists() {
            "; the old file is unchanged"
        } else {
            ""
        };
        format!("cannot write {}: {e}{kept}", path.display())
    })
}

/// A file that can be synced to disk.
trait Syncable {
    /// `fsync`.
    fn sync(&mut self) -> std::io::Result<()>;
}

impl Syncable for std::fs::File {
    fn sync(&mut self) -> std::io::Result<()> {
        self.sync_all()
    }
}

/// Reads a file of at most `cap` bytes as UTF-8 text (a UTF-8 byte-order mark is
/// dropped). The error names the file and the cap.
pub fn read_capped(path: &Path, cap: u64) -> Result<String, String> {
    let f = std::fs::File::open(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut bytes = Vec::new();
    f.take(cap + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    if bytes.len() as u64 > cap {
        return Err(format!(
            "{}: larger than {cap} bytes; not a file this program writes or reads",
            path.display()
        ));
    }
    let text = String::from_utf8(bytes)
        .map_err(|e| format!("{}: not UTF-8 text ({e})", path.display()))?;
    Ok(text
        .strip_prefix('\u{feff}')
        .map(str::to_owned)
        .unwrap_or(text))
}

/// An output folder owned by one run: everything goes into [`RunDir::path`] (a staging
/// folder) until [`RunDir::commit`] puts it in place of the target. Dropped without commit
/// (an error), the staging folder is removed and the target left as it was.
#[derive(Debug)]
pub struct RunDir {
    target: PathBuf,
    staging: PathBuf,
    lock: PathBuf,
    committed: bool,
}

fn sibling(target: &Path, suffix: &str) -> PathBuf {
    let parent = match target.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    parent.join(format!(".{name}.{suffix}"))
}

/// Whether a process with this pid runs (Linux: /proc; elsewhere assume it does).
fn alive(pid: u32) -> bool {
    if cfg!(target_os = "linux") {
        Path::new(&format!("/proc/{pid}")).exists()
    } else {
        true
    }
}

impl RunDir {
    /// Takes `target` for a run: refuses a folder with files not written by a run of this
    /// program, or one another live run is writing into.
    pub fn begin(target: &Path) -> Result<Self, String> {
        if let Some(parent) = target.parent().filter(|p| !p.as_os_str().is_empty()) {
            std::fs::create_dir_all(parent)
                .map_err(|e| format!("cannot create {}: {e}", parent.display()))?;
        }
        if target.exists() {
            if !target.is_dir() {
                return Err(format!(
                    "--out {}: exists and is not a folder",
                    target.display()
                ));
            }
            let mut entries =
                std::fs::read_dir(target).map_err(|e| format!("{}: {e}", target.display()))?;
            let empty = entries.next().is_none();
            if !empty && !target.join(MARKER).exists() {
                return Err(format!(
                    "--out {}: the folder holds files that no run of arm26 wrote (no {MARKER}); \
                     choose a new or empty folder, nothing was changed",
                    target.display()
                ));
            }
        }
        let lock = sibling(target, "lock");
        Self::take_lock(&lock, target)?;
        Self::remove_stale_staging(target);
        let staging = sibling(target, &format!("partial-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&staging);
        if let Err(e) = std::fs::create_dir(&staging) {
            let _ = std::fs::remove_dir_all(&lock);
            unregister_temporary(&lock);
            return Err(format!("cannot create {}: {e}", staging.display()));
        }
        register_temporary(&staging);
        Ok(Self {
            target: target.to_path_buf(),
            staging,
            lock,
            committed: false,
        })
    }

    fn take_lock(lock: &Path, target: &Path) -> Result<(), String> {
        for _ in 0..2 {
            match std::fs::create_dir(lock) {
                Ok(()) => {
                    register_temporary(lock);
                    std::fs::write(lock.join("pid"), std::process::id().to_string())
                        .map_err(|e| format!("cannot write {}: {e}", lock.display()))?;
                    return Ok(());
                }
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                    let pid = std::fs::read_to_string(lock.join("pid"))
                        .ok()
                        .and_then(|s| s.trim().parse::<u32>().ok());
                    match pid {
                        Some(p) if p != std::process::id() && !alive(p) => {
                            // a run that was killed: its lock is stale
                            let _ = std::fs::remove_dir_all(lock);
                        }
                        Some(p) => {
                            return Err(format!(
                                "--out {}: another run (pid {p}) is writing into it; wait for it or choose another folder",
                                target.display()
                            ))
                        }
                        None => {
                            return Err(format!(
                                "--out {}: another run is starting to write into it ({} exists); wait for it or choose another folder",
                                target.display(),
                                lock.display()
                            ))
                        }
                    }
                }
                Err(e) => return Err(format!("cannot create {}: {e}", lock.display())),
            }
        }
        Err(format!("--out {}: cannot take its lock", target.display()))
    }

    /// Removes the staging folders of runs of `target` that were killed (their pid is no
    /// longer alive); called with the lock held.
    fn remove_stale_staging(target: &Path) {
        let prefix = sibling(target, "partial-");
        let (Some(dir), Some(stem)) = (prefix.parent(), prefix.file_name()) else {
            return;
        };
        let stem = stem.to_string_lossy().into_owned();
        let Ok(entries) = std::fs::read_dir(dir) else {
            return;
        };
        for e in entries.filter_map(Result::ok) {
            let name = e.file_name().to_string_lossy().into_owned();
            let pid = name.strip_prefix(&stem).and_then(|p| p.parse::<u32>().ok());
            if pid.is_some_and(|p| p != std::process::id() && !alive(p)) {
                let _ = std::fs::remove_dir_all(e.path());
            }
        }
    }

    /// The folder to write into.
    pub fn path(&self) -> &Path {
        &self.staging
    }

    /// The folder the results will be in after [`RunDir::commit`].
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// Marks the staging folder complete and puts it in place of the target (the earlier
    /// run's folder, if any, is removed).
    pub fn commit(mut self) -> Result<PathBuf, String> {
        std::fs::write(
            self.staging.join(MARKER),
            "complete output of one arm26 run\n",
        )
        .map_err(|e| format!("cannot write {}: {e}", self.staging.display()))?;
        let old = sibling(&self.target, &format!("old-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&old);
        if self.target.exists() {
            std::fs::rename(&self.target, &old)
                .map_err(|e| format!("cannot move {} aside: {e}", self.target.display()))?;
            register_temporary(&old);
        }
        if let Err(e) = std::fs::rename(&self.staging, &self.target) {
            // put the earlier result back
            let _ = std::fs::rename(&old, &self.target);
            unregister_temporary(&old);
            return Err(format!(
                "cannot move the results into {}: {e}; the earlier results are unchanged",
                self.target.display()
            ));
        }
        unregister_temporary(&self.staging);
        let _ = std::fs::remove_dir_all(&old);
        unregister_temporary(&old);
        self.committed = true;
        Ok(self.target.clone())
    }
}

impl Drop for RunDir {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_dir_all(&self.staging);
            unregister_temporary(&self.staging);
        }
        let _ = std::fs::remove_dir_all(&self.lock);
        unregister_temporary(&self.lock);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(tag: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("arm26-files-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).expect("scratch");
        d
    }

    #[test]
    fn an_atomic_write_replaces_or_keeps_the_old_file() {
        let d = scratch("atomic");
        let f = d.join("control.json");
        write_atomic(&f, b"old", true).expect("first");
        write_atomic(&f, b"new", true).expect("second");
        assert_eq!(std::fs::read(&f).expect("read"), b"new");
        // a write that cannot happen (the target is a folder) keeps nothing half-written
        let sub = d.join("sub");
        std::fs::create_dir(&sub).expect("dir");
        std::fs::write(sub.join("x"), "x").expect("x");
        let e = write_atomic(&sub, b"x", false).unwrap_err();
        assert!(e.contains("cannot write"), "{e}");
        let leftovers: Vec<_> = std::fs::read_dir(&d)
            .expect("ls")
            .filter_map(|e| e.ok())
            .filter(|e| e.file_name().to_string_lossy().contains(".tmp-"))
            .collect();
        assert!(leftovers.is_empty(), "{leftovers:?}");
        let _ = std::fs::remove_dir_all(&d);
    }

    /// A file that takes `room` bytes, then fails as a full disk does (ENOSPC).
    struct FullDisk {
        file: std::fs::File,
        room: usize,
    }

    impl Write for FullDisk {
        fn write(&mut self, b: &[u8]) -> std::io::Result<usize> {
            if self.room == 0 {
                return Err(std::io::Error::from_raw_os_error(28));
            }
            let n = b.len().min(self.room);
            self.room -= n;
            self.file.write(&b[..n])
        }
        fn flush(&mut self) -> std::io::Result<()> {
            self.file.flush()
        }
    }

    impl Syncable for FullDisk {
        fn sync(&mut self) -> std::io::Result<()> {
            self.file.sync_all()
        }
    }

    #[test]
    fn a_full_disk_leaves_the_parameter_file_intact() {
        let d = scratch("full");
        let f = d.join("control.json");
        std::fs::write(&f, "{\"old\": true}").expect("old");
        let e = write_atomic_with(&f, &[b'x'; 4096], true, |p| {
            Ok(FullDisk {
                file: std::fs::File::create(p)?,
                room: 100,
            })
        })
        .unwrap_err();
        assert!(e.contains("the old file is unchanged"), "{e}");
        assert_eq!(std::fs::read(&f).expect("kept"), b"{\"old\": true}");
        let names: Vec<String> = std::fs::read_dir(&d)
            .expect("ls")
            .filter_map(|e| e.ok())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect();
        assert_eq!(names, ["control.json"], "the temporary file was left");
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn a_run_folder_never_mixes_two_runs_and_refuses_foreign_files() {
        let d = scratch("rundir");
        let out = d.join("out");
        let run = RunDir::begin(&out).expect("first run");
        std::fs::write(run.path().join("a.csv"), "1").expect("a");
        std::fs::write(run.path().join("b.csv"), "1").expect("b");
        // a second run while the first writes is refused
        let e = RunDir::begin(&out).unwrap_err();
        assert!(e.contains("another run"), "{e}");
        run.commit().expect("commit");
        assert!(out.join("a.csv").exists() && out.join(MARKER).exists());
        // a later, smaller run replaces the whole folder
        let run = RunDir::begin(&out).expect("second run");
        std::fs::write(run.path().join("c.csv"), "2").expect("c");
        run.commit().expect("commit");
        assert!(
            !out.join("a.csv").exists(),
            "files of the earlier run were left"
        );
        assert!(out.join("c.csv").exists());
        // a failing run (dropped) leaves the earlier result
        let run = RunDir::begin(&out).expect("third run");
        std::fs::write(run.path().join("d.csv"), "3").expect("d");
        drop(run);
        assert!(out.join("c.csv").exists() && !out.join("d.csv").exists());
        // a folder of the user's is not ours to replace
        let mine = d.join("params");
        std::fs::create_dir(&mine).expect("mine");
        std::fs::write(mine.join("control.json"), "{}").expect("json");
        let e = RunDir::begin(&mine).unwrap_err();
        assert!(e.contains("no run of arm26 wrote"), "{e}");
        assert_eq!(
            std::fs::read(mine.join("control.json")).expect("kept"),
            b"{}"
        );
        let left: Vec<_> = std::fs::read_dir(&d)
            .expect("ls")
            .filter_map(|e| e.ok())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .filter(|n| n.starts_with('.'))
            .collect();
        assert!(left.is_empty(), "leftovers {left:?}");
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn a_stale_lock_of_a_dead_process_is_taken_over() {
        let d = scratch("stale");
        let out = d.join("out");
        let lock = sibling(&out, "lock");
        std::fs::create_dir_all(&lock).expect("lock");
        // pid 0 is never a user process; /proc/0 does not exist
        std::fs::write(lock.join("pid"), "0").expect("pid");
        let run = RunDir::begin(&out).expect("stale lock taken over");
        run.commit().expect("commit");
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn reads_are_capped() {
        let d = scratch("cap");
        let f = d.join("big.json");
        std::fs::write(&f, "\u{feff}{}").expect("write");
        assert_eq!(read_capped(&f, 100).expect("small"), "{}");
        std::fs::write(&f, vec![b'x'; 1000]).expect("write");
        let e = read_capped(&f, 100).unwrap_err();
        assert!(e.contains("larger than 100 bytes"), "{e}");
        if Path::new("/dev/zero").exists() {
            assert!(read_capped(Path::new("/dev/zero"), 1 << 20).is_err());
        }
        let _ = std::fs::remove_dir_all(&d);
    }
}

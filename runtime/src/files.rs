//! Reading and writing the files a user names, safely whatever they name: the one
//! mechanism behind every read (`snnc` and the replay binary: models, tables, datasets,
//! input CSVs) and every write (probe CSVs, exports, generated crates, `fmt`).
//!
//! - Reads accept regular files only and stop at a size limit before reading past it:
//!   `/dev/zero`, a FIFO (whose `open` blocks until a writer comes) or a pipe on
//!   `/dev/stdin` are refused at once instead of filling memory or hanging.
//! - Writes replace a regular file atomically (a temporary file beside it, then a rename,
//!   so an interrupted write leaves the old file and no temporary); go through a symlink to
//!   its target (the link stays a link); write a character device (`/dev/null`) or a FIFO
//!   in place instead of replacing it with a regular file, which as root would replace the
//!   machine's `/dev/null`; and refuse block devices, sockets, directories and read-only
//!   files.

use std::fmt;
use std::format;
use std::fs::{File, Metadata, OpenOptions};
use std::io::{self, Read, Write};
use std::path::{Path, PathBuf};
use std::string::String;
use std::vec::Vec;

/// Why a file could not be read.
#[derive(Debug)]
pub enum ReadError {
    /// Not a regular file: what it is ("a FIFO", "a character device", …).
    NotRegular(&'static str),
    /// Larger than `limit` bytes.
    TooLarge {
        limit: u64,
    },
    Io(io::Error),
}

impl fmt::Display for ReadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReadError::NotRegular("a directory") => f.write_str("it is a directory"),
            ReadError::NotRegular(kind) => {
                write!(f, "it is {kind}, not a regular file; save the data to a file and name that")
            }
            ReadError::TooLarge { limit } => write!(f, "it is larger than the limit of {} MiB", limit >> 20),
            ReadError::Io(e) => match e.kind() {
                io::ErrorKind::NotFound => f.write_str("no such file"),
                io::ErrorKind::PermissionDenied => f.write_str("permission denied"),
                _ => write!(f, "{e}"),
            },
        }
    }
}

impl std::error::Error for ReadError {}

/// What a file system object is, for messages; `None` for a regular file.
fn special_kind(md: &Metadata) -> Option<&'static str> {
    let t = md.file_type();
    if t.is_file() {
        return None;
    }
    if t.is_dir() {
        return Some("a directory");
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return Some("a FIFO or pipe");
        }
        if t.is_char_device() {
            return Some("a character device");
        }
        if t.is_block_device() {
            return Some("a block device");
        }
        if t.is_socket() {
            return Some("a socket");
        }
    }
    Some("not a regular file")
}

/// Open `path` for reading if it is a regular file (after symlinks) of at most `limit`
/// bytes; the reader stops one byte past the limit, in case the file grows meanwhile.
pub fn open_bounded(path: &Path, limit: u64) -> Result<io::Take<File>, ReadError> {
    let md = std::fs::metadata(path).map_err(ReadError::Io)?;
    if let Some(kind) = special_kind(&md) {
        return Err(ReadError::NotRegular(kind));
    }
    if md.len() > limit {
        return Err(ReadError::TooLarge { limit });
    }
    Ok(File::open(path).map_err(ReadError::Io)?.take(limit + 1))
}

/// The bytes of a regular file of at most `limit` bytes.
pub fn read_bounded(path: &Path, limit: u64) -> Result<Vec<u8>, ReadError> {
    let mut bytes = Vec::new();
    open_bounded(path, limit)?.read_to_end(&mut bytes).map_err(ReadError::Io)?;
    if bytes.len() as u64 > limit {
        return Err(ReadError::TooLarge { limit });
    }
    Ok(bytes)
}

/// Whether `a` and `b` name the same existing file (after symlinks): an output must not
/// overwrite an input.
pub fn same_file(a: &Path, b: &Path) -> bool {
    match (std::fs::metadata(a), std::fs::metadata(b)) {
        #[cfg(unix)]
        (Ok(x), Ok(y)) => {
            use std::os::unix::fs::MetadataExt;
            x.dev() == y.dev() && x.ino() == y.ino()
        }
        #[cfg(not(unix))]
        (Ok(_), Ok(_)) => std::fs::canonicalize(a).ok() == std::fs::canonicalize(b).ok(),
        _ => false,
    }
}

fn refuse(path: &Path, why: &str) -> io::Error {
    io::Error::other(format!("`{}` {why}", path.display()))
}

/// Write `bytes` to `path` by the rules of the module documentation.
pub fn write_file(path: &Path, bytes: &[u8]) -> io::Result<()> {
    let mut out = Output::create(path)?;
    out.write_all(bytes)?;
    out.finish()
}

/// A file being written by the rules of the module documentation, in pieces (a long
/// simulation streams its rows): a regular file is written beside the target and renamed
/// over it by [`Output::finish`]; dropped unfinished, the temporary file is removed and
/// the target is as it was. A device or FIFO is written in place as the pieces come.
pub struct Output {
    file: File,
    /// `(temporary, target)` for a regular file.
    rename: Option<(PathBuf, PathBuf)>,
}

impl Output {
    /// Check `path` and open what will be written.
    pub fn create(path: &Path) -> io::Result<Output> {
        let target = resolve_symlinks(path)?;
        let permissions = match std::fs::metadata(&target) {
            Ok(md) if md.is_file() => {
                if md.permissions().readonly() {
                    return Err(refuse(&target, "is read-only; not rewritten"));
                }
                Some(md.permissions())
            }
            Ok(md) => {
                return match special_kind(&md) {
                    Some(kind @ ("a FIFO or pipe" | "a character device")) => {
                        let file = OpenOptions::new().write(true).open(&target).map_err(|e| {
                            io::Error::new(e.kind(), format!("cannot open `{}` ({kind}): {e}", target.display()))
                        })?;
                        Ok(Output { file, rename: None })
                    }
                    Some(kind) => Err(refuse(
                        &target,
                        &format!("is {kind}; snnc writes regular files, FIFOs and character devices only"),
                    )),
                    None => unreachable!("a regular file is handled above"),
                };
            }
            Err(e) if e.kind() == io::ErrorKind::NotFound => None,
            Err(e) => return Err(e),
        };
        let dir = target.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
        let name = target.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        let (tmp, file) = temporary(dir, &name)?;
        let out = Output { file, rename: Some((tmp, target)) };
        if let Some(p) = permissions {
            out.file.set_permissions(p)?;
        }
        Ok(out)
    }

    /// Write a piece (callers write whole records, so an interrupted run that still
    /// finishes keeps whole records only).
    pub fn write_all(&mut self, bytes: &[u8]) -> io::Result<()> {
        self.file.write_all(bytes)
    }

    /// Complete the write: a regular file replaces the target now.
    pub fn finish(mut self) -> io::Result<()> {
        self.file.flush()?;
        match self.rename.take() {
            Some((tmp, target)) => {
                let done = self.file.sync_all().and_then(|()| std::fs::rename(&tmp, &target));
                if done.is_err() {
                    let _ = std::fs::remove_file(&tmp);
                }
                done
            }
            None => Ok(()),
        }
    }
}

impl Drop for Output {
    fn drop(&mut self) {
        if let Some((tmp, _)) = self.rename.take() {
            let _ = std::fs::remove_file(tmp);
        }
    }
}

/// The file a path names after following its symlinks; a dangling link names the file
/// it points to (created there).
fn resolve_symlinks(path: &Path) -> io::Result<PathBuf> {
    let mut p = path.to_path_buf();
    for _ in 0..40 {
        match std::fs::symlink_metadata(&p) {
            Ok(md) if md.file_type().is_symlink() => {
                let to = std::fs::read_link(&p)?;
                p = match p.parent() {
                    Some(dir) if to.is_relative() => dir.join(to),
                    _ => to,
                };
            }
            _ => return Ok(p),
        }
    }
    Err(refuse(path, "is a loop of symbolic links"))
}

/// A new file `.<name>.<pid>-<n>.tmp` in `dir`, created exclusively (never an existing
/// file or a link planted under that name).
fn temporary(dir: &Path, name: &str) -> io::Result<(PathBuf, File)> {
    static COUNTER: core::sync::atomic::AtomicU32 = core::sync::atomic::AtomicU32::new(0);
    loop {
        let n = COUNTER.fetch_add(1, core::sync::atomic::Ordering::Relaxed);
        let tmp = dir.join(format!(".{name}.{}-{n}.tmp", std::process::id()));
        match OpenOptions::new().write(true).create_new(true).open(&tmp) {
            Ok(f) => return Ok((tmp, f)),
            Err(e) if e.kind() == io::ErrorKind::AlreadyExists && n < 1000 => continue,
            Err(e) => return Err(io::Error::new(e.kind(), format!("cannot write in `{}`: {e}", dir.display()))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::string::{String, ToString};

    fn scratch(tag: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("snnc-files-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn reads_stop_at_the_limit_and_refuse_special_files() {
        let d = scratch("read");
        let f = d.join("a.txt");
        std::fs::write(&f, "hello").unwrap();
        assert_eq!(read_bounded(&f, 5).unwrap(), b"hello");
        assert!(matches!(read_bounded(&f, 4), Err(ReadError::TooLarge { limit: 4 })));
        assert!(matches!(read_bounded(&d, 100), Err(ReadError::NotRegular("a directory"))));
        let t = std::time::Instant::now();
        let e = read_bounded(Path::new("/dev/zero"), 1 << 20).unwrap_err();
        assert!(matches!(e, ReadError::NotRegular("a character device")), "{e}");
        assert!(t.elapsed().as_millis() < 100);
        assert!(read_bounded(&d.join("missing"), 1).unwrap_err().to_string().contains("no such file"));
        let _ = std::fs::remove_dir_all(&d);
    }

    #[cfg(unix)]
    #[test]
    fn a_fifo_is_refused_without_blocking() {
        let d = scratch("fifo");
        let fifo = d.join("p");
        assert!(std::process::Command::new("mkfifo").arg(&fifo).status().unwrap().success());
        assert!(matches!(read_bounded(&fifo, 100), Err(ReadError::NotRegular("a FIFO or pipe"))));
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn writes_replace_regular_files_and_follow_links() {
        let d = scratch("write");
        let f = d.join("out.csv");
        write_file(&f, b"one").unwrap();
        write_file(&f, b"two").unwrap();
        assert_eq!(std::fs::read(&f).unwrap(), b"two");
        // Through a symlink: the target changes, the link stays.
        #[cfg(unix)]
        {
            let link = d.join("link.csv");
            std::os::unix::fs::symlink("out.csv", &link).unwrap();
            write_file(&link, b"three").unwrap();
            assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink());
            assert_eq!(std::fs::read(&f).unwrap(), b"three");
        }
        // No temporary file is left behind.
        let names: Vec<String> =
            std::fs::read_dir(&d).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
        assert!(names.iter().all(|n| !n.ends_with(".tmp")), "{names:?}");
        // A directory is refused.
        assert!(write_file(&d, b"x").unwrap_err().to_string().contains("is a directory"));
        // A write into a missing directory fails and creates nothing.
        assert!(write_file(&d.join("no/such/dir/x"), b"x").is_err());
        let _ = std::fs::remove_dir_all(&d);
    }

    #[cfg(unix)]
    #[test]
    fn devices_and_fifos_are_written_in_place() {
        let d = scratch("dev");
        // A null device of our own (root only), never the machine's /dev/null.
        let null = d.join("null");
        if std::process::Command::new("mknod").arg(&null).args(["c", "1", "3"]).status().is_ok_and(|s| s.success()) {
            write_file(&null, b"discarded").unwrap();
            assert_eq!(special_kind(&std::fs::metadata(&null).unwrap()), Some("a character device"));
        } else {
            // Visible past libtest's capture; CI runs as root, so there it fails.
            assert!(std::env::var_os("CI").is_none(), "devices_and_fifos_are_written_in_place: mknod needs root");
            let _ = writeln!(
                std::io::stderr(),
                "SKIPPED devices_and_fifos_are_written_in_place (device part): mknod needs root"
            );
        }
        let fifo = d.join("p");
        assert!(std::process::Command::new("mkfifo").arg(&fifo).status().unwrap().success());
        let reader = {
            let fifo = fifo.clone();
            std::thread::spawn(move || std::fs::read(fifo).unwrap())
        };
        write_file(&fifo, b"through the pipe").unwrap();
        assert_eq!(reader.join().unwrap(), b"through the pipe");
        assert_eq!(special_kind(&std::fs::metadata(&fifo).unwrap()), Some("a FIFO or pipe"));
        let _ = std::fs::remove_dir_all(&d);
    }

    #[cfg(unix)]
    #[test]
    fn read_only_files_are_not_rewritten() {
        use std::os::unix::fs::PermissionsExt;
        let d = scratch("ro");
        let f = d.join("m.snn");
        std::fs::write(&f, "old").unwrap();
        std::fs::set_permissions(&f, std::fs::Permissions::from_mode(0o444)).unwrap();
        let e = write_file(&f, b"new").unwrap_err();
        assert!(e.to_string().contains("read-only"), "{e}");
        assert_eq!(std::fs::read(&f).unwrap(), b"old");
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn an_unfinished_output_leaves_the_old_file_and_no_temporary() {
        let d = scratch("unfinished");
        let f = d.join("probes.csv");
        std::fs::write(&f, "old").unwrap();
        let mut out = Output::create(&f).unwrap();
        out.write_all(b"new rows").unwrap();
        drop(out);
        assert_eq!(std::fs::read(&f).unwrap(), b"old");
        assert_eq!(std::fs::read_dir(&d).unwrap().count(), 1, "only the old file");
        let mut out = Output::create(&f).unwrap();
        out.write_all(b"a,").unwrap();
        out.write_all(b"b\n").unwrap();
        out.finish().unwrap();
        assert_eq!(std::fs::read(&f).unwrap(), b"a,b\n");
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn same_file_sees_through_paths() {
        let d = scratch("same");
        let f = d.join("a");
        std::fs::write(&f, "x").unwrap();
        assert!(same_file(&f, &d.join(".").join("a")));
        assert!(!same_file(&f, &d.join("b")));
        let _ = std::fs::remove_dir_all(&d);
    }
}

/// A CSV field as RFC 4180 writes it: as it is, or in double quotes (inner quotes
/// doubled) when it holds a comma, a quote or a line break. Probe column names come from
/// table rows, which may hold any of them; the CSV readers (`snnc`'s and the replay's)
/// read such a header back to the same names.
pub fn csv_field(s: &str) -> std::borrow::Cow<'_, str> {
    if s.contains([',', '"', '\n', '\r']) {
        std::borrow::Cow::Owned(format!("\"{}\"", s.replace('"', "\"\"")))
    } else {
        std::borrow::Cow::Borrowed(s)
    }
}

#[cfg(test)]
mod csv_tests {
    use super::csv_field;

    #[test]
    fn fields_are_quoted_only_when_they_must_be() {
        assert_eq!(csv_field("position[Right_Hand_Pinky]"), "position[Right_Hand_Pinky]");
        assert_eq!(csv_field("a[x,y]"), "\"a[x,y]\"");
        assert_eq!(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
    }
}

/// The message for a CSV value that does not read as a finite number (shared by `snnc`'s
/// input reader and the replay's, so both say the same).
pub fn not_a_number(field: &str) -> String {
    if field.is_empty() {
        "an empty value: every column of a row needs a number".into()
    } else {
        format!("`{field}` is not a finite number")
    }
}

/// The message for a header column that names no model input channel; `index` is its
/// position (a `t` is only a time in the first).
pub fn unknown_column(name: &str, index: usize) -> String {
    if name == "t" && index > 0 {
        "`t` must be the first column (each row's time in seconds)".into()
    } else {
        format!("column `{name}` is not a model input channel")
    }
}

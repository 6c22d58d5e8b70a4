//! Sweeps beyond one machine: a sweep (`explore`, `sensitivity`) is a **plan** of
//! independent settings, **shards** of it evaluated anywhere (a SLURM job array, Dask
//! workers, one process), and a **merge** of the shards' rows. The one-process commands are
//! the same three steps in memory: the plan, every setting of it, the merge.
//!
//! **Plan** (JSON lines): a header line ([`Header`]: the kind, the options that generate the
//! settings, the control setting's hash, the number of settings, the plan's hash), then one
//! line per setting with a stable id (`first_id`, `first_id + 1`, …). The plan is a
//! function of its options: a merge regenerates it and refuses shards whose plan differs.
//! The hash (FNV-1a, 64 bits: a check against mix-ups, not a signature) covers the header
//! (with an empty `hash`) and every setting line.
//!
//! **Shard** `K/N` (1 ≤ K ≤ N): the settings at positions p (0-based, in plan order) with
//! p mod N = K − 1. Strided rather than contiguous blocks: neighbouring settings of a grid
//! differ in the last axis only and cost alike, so a block of them can be much dearer than
//! another block; strided shards mix every region of the grid and finish together. `K` from
//! 1 is SLURM's `--array=1-N`.
//!
//! **Shard output** `<dir>/<kind>-<hash>-<K>-of-<N>.jsonl`: a header line ([`ShardHeader`]:
//! the plan's header, K/N, the FMU's GUID), one row per setting in id order, an end line
//! (rows, wall time). It is written at the end with [`write_atomic`] (a temporary file
//! renamed into place), so it is complete or absent. Finished settings go to a journal
//! beside it (`.<name>.journal`, one line per setting, appended as each setting finishes):
//! a shard that is killed and run again skips the settings its journal holds
//! (per-setting granularity; an incomplete last line, from a kill mid-write, is dropped).
//! A shard whose output exists is not run again.
//!
//! **Rows** carry every number the merge needs, floats losslessly: finite numbers as JSON
//! numbers (shortest round-trip form, parsed exactly), NaN and ±∞ as the strings "NaN",
//! "inf", "-inf" ([`Real`]). Every row is decoded and encoded again before it is written,
//! and refused unless the two encodings agree.

use crate::master::files::write_atomic;
use rayon::prelude::*;
use serde::de::DeserializeOwned;
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::fmt;
use std::io::{BufRead, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Version of the plan format ([`Header::arm26_plan`]).
pub const PLAN_FORMAT: u32 = 1;
/// Version of the shard format ([`ShardHeader::arm26_shard`]).
pub const SHARD_FORMAT: u32 = 1;
/// Most shards of one plan.
pub const MAX_SHARDS: usize = 1_000_000;
/// Longest line read from a plan, a shard or a journal [bytes] (a row of `explore` is
/// about 12 KB).
pub const MAX_LINE_BYTES: usize = 4 << 20;

/// A float that survives JSON exactly: finite values as numbers, NaN and ±∞ as strings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Real(pub f64);

impl Serialize for Real {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let v = self.0;
        if v.is_finite() {
            s.serialize_f64(v)
        } else if v.is_nan() {
            s.serialize_str("NaN")
        } else if v > 0.0 {
            s.serialize_str("inf")
        } else {
            s.serialize_str("-inf")
        }
    }
}

impl<'de> Deserialize<'de> for Real {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl serde::de::Visitor<'_> for V {
            type Value = Real;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a number, \"NaN\", \"inf\" or \"-inf\"")
            }
            fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<Real, E> {
                Ok(Real(v))
            }
            fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<Real, E> {
                Ok(Real(v as f64))
            }
            fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<Real, E> {
                Ok(Real(v as f64))
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<Real, E> {
                match v {
                    "NaN" => Ok(Real(f64::NAN)),
                    "inf" => Ok(Real(f64::INFINITY)),
                    "-inf" => Ok(Real(f64::NEG_INFINITY)),
                    _ => Err(E::invalid_value(serde::de::Unexpected::Str(v), &self)),
                }
            }
        }
        d.deserialize_any(V)
    }
}

/// Reals of a fixed-size array.
pub fn reals<const N: usize>(v: [f64; N]) -> [Real; N] {
    v.map(Real)
}

/// Floats of a fixed-size array of reals.
pub fn floats<const N: usize>(v: [Real; N]) -> [f64; N] {
    v.map(|r| r.0)
}

/// FNV-1a, 64 bits: a stable hash (the same on every platform and version, unlike std's).
#[derive(Clone, Debug)]
pub struct Fnv(u64);

impl Default for Fnv {
    fn default() -> Self {
        Self(0xcbf2_9ce4_8422_2325)
    }
}

impl Fnv {
    /// Adds bytes.
    pub fn update(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }

    /// The hash as 16 hex digits.
    pub fn hex(&self) -> String {
        format!("{:016x}", self.0)
    }
}

/// The hash of a value's JSON (the control setting: a plan records it so that a shard
/// refuses another setting).
pub fn hash_of(value: &impl Serialize) -> Result<String, String> {
    let text = serde_json::to_string(value).map_err(|e| e.to_string())?;
    let mut h = Fnv::default();
    h.update(text.as_bytes());
    Ok(h.hex())
}

/// Most distinct strings [`intern`] keeps.
const MAX_INTERNED: usize = 4096;

static INTERNED: Mutex<Vec<&'static str>> = Mutex::new(Vec::new());

/// A `&'static str` equal to `s`, each distinct string allocated once (the findings' units
/// and the structure's requirements are `&'static str` in memory; a row carries them as
/// text). Errors past [`MAX_INTERNED`] distinct strings (no row of ours has that many).
pub fn intern(s: &str) -> Result<&'static str, String> {
    let mut v = INTERNED
        .lock()
        .map_err(|_| "the string table is poisoned".to_owned())?;
    if let Some(x) = v.iter().find(|x| **x == s) {
        return Ok(x);
    }
    if v.len() >= MAX_INTERNED {
        return Err(format!(
            "more than {MAX_INTERNED} distinct units and requirements in the rows; not rows of this program"
        ));
    }
    let leaked: &'static str = Box::leak(s.to_owned().into_boxed_str());
    v.push(leaked);
    Ok(leaked)
}

/// Shard `k` of `n` (1 ≤ k ≤ n): the settings at positions p with p mod n = k − 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Shard {
    /// Which, from 1.
    pub k: usize,
    /// Of how many.
    pub n: usize,
}

impl Shard {
    /// The whole plan (1/1).
    pub const WHOLE: Shard = Shard { k: 1, n: 1 };

    /// Parses `K/N`; the error names the value.
    pub fn parse(s: &str) -> Result<Self, String> {
        let bad = |why: String| format!("--shard {s:?}: {why}");
        let (k, n) = s
            .trim()
            .split_once('/')
            .ok_or_else(|| bad("expected K/N, e.g. 3/100 (shard 3 of 100)".into()))?;
        let k: usize = k
            .trim()
            .parse()
            .map_err(|_| bad(format!("K {k:?} is not a whole number")))?;
        let n: usize = n
            .trim()
            .parse()
            .map_err(|_| bad(format!("N {n:?} is not a whole number")))?;
        if !(1..=MAX_SHARDS).contains(&n) {
            return Err(bad(format!("N = {n} must be in [1, {MAX_SHARDS}]")));
        }
        if !(1..=n).contains(&k) {
            return Err(bad(format!(
                "K = {k} must be in [1, {n}] (shards count from 1, as SLURM's --array=1-{n})"
            )));
        }
        Ok(Self { k, n })
    }

    /// Whether the setting at `position` (0-based, in plan order) is in this shard.
    pub fn holds(&self, position: usize) -> bool {
        position % self.n == self.k - 1
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.k, self.n)
    }
}

/// The first line of a plan.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Header<O> {
    /// Format version ([`PLAN_FORMAT`]).
    pub arm26_plan: u32,
    /// What the plan is ("explore-grid", "explore-refine", "sensitivity-oat",
    /// "sensitivity-sobol").
    pub kind: String,
    /// The options that generate its settings.
    pub options: O,
    /// Hash of the control setting ([`hash_of`] of the parameters) it was made with.
    pub control_hash: String,
    /// The plan it was derived from (a refinement: the grid's hash).
    pub parent: Option<String>,
    /// Id of its first setting (the others follow).
    pub first_id: u64,
    /// Number of settings.
    pub count: u64,
    /// Hash of the plan (empty while it is computed).
    pub hash: String,
}

/// A setting of a plan: anything with a stable id.
pub trait Item: Serialize + DeserializeOwned + Clone + Send + Sync {
    /// Its id.
    fn id(&self) -> u64;
}

/// A row of a shard: the result of one setting.
pub trait Row: Serialize + DeserializeOwned + Send {
    /// The id of its setting.
    fn id(&self) -> u64;
}

/// JSON of `value` on one line, checked to decode into a value that encodes the same.
pub fn encode_checked<T: Serialize + DeserializeOwned>(value: &T) -> Result<String, String> {
    let text = serde_json::to_string(value).map_err(|e| format!("cannot encode: {e}"))?;
    let back: T = serde_json::from_str(&text)
        .map_err(|e| format!("an encoded row does not decode ({e}): {text:.200}"))?;
    let again = serde_json::to_string(&back).map_err(|e| format!("cannot encode: {e}"))?;
    if again != text {
        return Err(format!(
            "a row does not survive its encoding (first: {text:.200}; again: {again:.200})"
        ));
    }
    Ok(text)
}

/// A plan: its header and its settings.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan<O, I> {
    /// The header (with the hash).
    pub header: Header<O>,
    /// The settings, ids consecutive from `header.first_id`.
    pub items: Vec<I>,
}

impl<O: Serialize + DeserializeOwned + Clone, I: Item> Plan<O, I> {
    /// A plan of `items` (ids consecutive from `first_id`), with its hash.
    pub fn new(
        kind: &str,
        options: O,
        control_hash: &str,
        parent: Option<String>,
        first_id: u64,
        items: Vec<I>,
    ) -> Result<Self, String> {
        for (k, it) in items.iter().enumerate() {
            if it.id() != first_id + k as u64 {
                return Err(format!(
                    "{kind}: setting {k} has id {}, expected {}",
                    it.id(),
                    first_id + k as u64
                ));
            }
        }
        let mut header = Header {
            arm26_plan: PLAN_FORMAT,
            kind: kind.to_owned(),
            options,
            control_hash: control_hash.to_owned(),
            parent,
            first_id,
            count: items.len() as u64,
            hash: String::new(),
        };
        let mut h = Fnv::default();
        h.update(header_line(&header)?.as_bytes());
        for it in &items {
            h.update(encode_checked(it)?.as_bytes());
            h.update(b"\n");
        }
        header.hash = h.hex();
        Ok(Self { header, items })
    }

    /// The plan file's text.
    pub fn to_text(&self) -> Result<String, String> {
        let mut s = serde_json::to_string(&self.header).map_err(|e| e.to_string())?;
        s.push('\n');
        for it in &self.items {
            s.push_str(&encode_checked(it)?);
            s.push('\n');
        }
        Ok(s)
    }

    /// Writes the plan file atomically.
    pub fn write(&self, path: &Path) -> Result<(), String> {
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir)
                .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        }
        write_atomic(path, self.to_text()?.as_bytes(), true)
    }

    /// The settings of one shard, in plan order.
    pub fn shard_items(&self, shard: Shard) -> Vec<I> {
        self.items
            .iter()
            .enumerate()
            .filter(|(p, _)| shard.holds(*p))
            .map(|(_, it)| it.clone())
            .collect()
    }

    /// Reads a plan file of one of `kinds`, streaming, and keeps the settings of `shard`:
    /// the header, those settings, and checks of the format, the count, the ids and the
    /// hash. The errors name the file and the line.
    pub fn read_shard(path: &Path, kinds: &[&str], shard: Shard) -> Result<Self, String> {
        let at = |line: usize, why: String| format!("plan {} line {line}: {why}", path.display());
        let file =
            std::fs::File::open(path).map_err(|e| format!("plan {}: {e}", path.display()))?;
        let mut lines = Lines::new(std::io::BufReader::new(file));
        let first = lines
            .next_line()
            .map_err(|e| at(1, e))?
            .ok_or_else(|| format!("plan {}: empty file", path.display()))?;
        let header: Header<O> = parse_header(&first, kinds).map_err(|e| at(1, e))?;
        let mut unhashed = header.clone();
        unhashed.hash = String::new();
        let mut h = Fnv::default();
        h.update(header_line(&unhashed)?.as_bytes());
        let mut items = Vec::new();
        let mut n = 0u64;
        while let Some(line) = lines.next_line().map_err(|e| at(n as usize + 2, e))? {
            if line.trim().is_empty() {
                continue;
            }
            let it: I = serde_json::from_str(&line)
                .map_err(|e| at(n as usize + 2, format!("not a setting of this plan ({e})")))?;
            if it.id() != header.first_id + n {
                return Err(at(
                    n as usize + 2,
                    format!(
                        "setting id {} where {} was expected (ids run from {} without gaps)",
                        it.id(),
                        header.first_id + n,
                        header.first_id
                    ),
                ));
            }
            h.update(line.as_bytes());
            h.update(b"\n");
            if shard.holds(n as usize) {
                items.push(it);
            }
            n += 1;
        }
        if n != header.count {
            return Err(format!(
                "plan {}: {n} settings, but its header says {} (a truncated or edited file)",
                path.display(),
                header.count
            ));
        }
        if h.hex() != header.hash {
            return Err(format!(
                "plan {}: its content hashes to {}, but its header says {} (an edited or damaged file; make the plan again)",
                path.display(),
                h.hex(),
                header.hash
            ));
        }
        Ok(Self { header, items })
    }
}

/// The header's line with its hash field as given (for hashing: empty).
fn header_line<O: Serialize>(h: &Header<O>) -> Result<String, String> {
    let mut s = serde_json::to_string(h).map_err(|e| e.to_string())?;
    s.push('\n');
    Ok(s)
}

/// What the first line of a plan or shard file says it is.
#[derive(Deserialize)]
struct Probe {
    arm26_plan: Option<u32>,
    kind: Option<String>,
    arm26_shard: Option<u32>,
    plan: Option<ProbePlan>,
}

#[derive(Deserialize)]
struct ProbePlan {
    kind: String,
    hash: String,
}

/// The kind of the plan file at `path` (its first line), checked to be a plan of ours.
pub fn plan_kind(path: &Path) -> Result<String, String> {
    let file = std::fs::File::open(path).map_err(|e| format!("plan {}: {e}", path.display()))?;
    let first = Lines::new(std::io::BufReader::new(file))
        .next_line()
        .map_err(|e| format!("plan {} line 1: {e}", path.display()))?
        .ok_or_else(|| format!("plan {}: empty file", path.display()))?;
    let p: Probe = serde_json::from_str(&first)
        .map_err(|e| format!("plan {} line 1: not a plan of arm26 ({e})", path.display()))?;
    match (p.arm26_plan, p.kind, p.arm26_shard) {
        (Some(PLAN_FORMAT), Some(kind), _) => Ok(kind),
        (Some(v), _, _) => Err(format!(
            "plan {}: format {v}, this program reads format {PLAN_FORMAT}",
            path.display()
        )),
        (None, _, Some(_)) => Err(format!(
            "plan {}: a shard's output, not a plan (give the plan file made with --plan)",
            path.display()
        )),
        _ => Err(format!(
            "plan {} line 1: not a plan of arm26 (no \"arm26_plan\")",
            path.display()
        )),
    }
}

fn parse_header<O: DeserializeOwned>(line: &str, kinds: &[&str]) -> Result<Header<O>, String> {
    let p: Probe = serde_json::from_str(line).map_err(|e| format!("not a plan of arm26 ({e})"))?;
    match (p.arm26_plan, &p.kind) {
        (Some(PLAN_FORMAT), Some(k)) if kinds.contains(&k.as_str()) => {}
        (Some(PLAN_FORMAT), Some(k)) => {
            return Err(format!("a plan of kind {k:?}, expected one of {kinds:?}"))
        }
        (Some(v), _) => {
            return Err(format!(
                "plan format {v}, this program reads format {PLAN_FORMAT}"
            ))
        }
        _ => return Err("not a plan of arm26 (no \"arm26_plan\")".into()),
    }
    serde_json::from_str(line).map_err(|e| format!("a malformed plan header ({e})"))
}

/// Lines of a reader, each at most [`MAX_LINE_BYTES`], without their end of line; an
/// unterminated last line is returned with `complete` false by [`Lines::next_raw`].
pub struct Lines<R> {
    reader: R,
    buf: Vec<u8>,
}

impl<R: BufRead> Lines<R> {
    /// Lines of `reader`.
    pub fn new(reader: R) -> Self {
        Self {
            reader,
            buf: Vec::new(),
        }
    }

    /// The next line and whether it ended with a newline; None at the end.
    pub fn next_raw(&mut self) -> Result<Option<(String, bool)>, String> {
        self.buf.clear();
        let mut limited = std::io::Read::take(self.reader.by_ref(), MAX_LINE_BYTES as u64 + 1);
        let n = limited
            .read_until(b'\n', &mut self.buf)
            .map_err(|e| e.to_string())?;
        if n == 0 {
            return Ok(None);
        }
        let complete = self.buf.last() == Some(&b'\n');
        if !complete && n > MAX_LINE_BYTES {
            return Err(format!("a line longer than {MAX_LINE_BYTES} bytes"));
        }
        if complete {
            self.buf.pop();
            if self.buf.last() == Some(&b'\r') {
                self.buf.pop();
            }
        }
        let s = String::from_utf8(std::mem::take(&mut self.buf))
            .map_err(|_| "not UTF-8 text".to_owned())?;
        Ok(Some((s, complete)))
    }

    /// The next line (terminated or not); None at the end.
    pub fn next_line(&mut self) -> Result<Option<String>, String> {
        Ok(self.next_raw()?.map(|(s, _)| s))
    }
}

/// The first line of a shard's output and journal.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShardHeader<O> {
    /// Format version ([`SHARD_FORMAT`]).
    pub arm26_shard: u32,
    /// The plan's header.
    pub plan: Header<O>,
    /// Which shard ("K/N").
    pub shard: String,
    /// GUID of the FMU the shard ran (a merge refuses shards of different FMUs).
    pub fmu_guid: String,
    /// The program and its version.
    pub program: String,
}

/// The last line of a shard's output.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShardEnd {
    /// Rows written.
    pub rows: u64,
    /// Rows taken from the journal of an earlier, interrupted run.
    pub resumed: u64,
    /// Wall time of this run of the shard [s].
    pub wall_seconds: f64,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct EndLine {
    end: ShardEnd,
}

/// How long a sweep took, for its report.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Timing {
    /// One process: its wall time [s].
    Wall(f64),
    /// Merged shards: the sum of their runs' wall times [s] and how many there were.
    Shards {
        /// Summed wall time [s].
        wall: f64,
        /// Shard outputs merged.
        shards: usize,
    },
}

impl Timing {
    /// The wall time [s] (summed over shards).
    pub fn seconds(&self) -> f64 {
        match *self {
            Self::Wall(w) | Self::Shards { wall: w, .. } => w,
        }
    }

    /// "12.3 s wall", or "12.3 s wall summed over 4 shard runs".
    pub fn text(&self) -> String {
        match *self {
            Self::Wall(w) => format!("{w:.1} s wall"),
            Self::Shards { wall, shards } => {
                format!("{wall:.1} s wall summed over {shards} shard runs")
            }
        }
    }
}

/// The file name of a shard's output.
pub fn shard_file_name(kind: &str, hash: &str, shard: Shard) -> String {
    format!("{kind}-{hash}-{}-of-{}.jsonl", shard.k, shard.n)
}

/// What [`run_shard`] did.
#[derive(Debug, Clone, PartialEq)]
pub enum ShardRun {
    /// The shard's output existed: nothing ran.
    AlreadyDone(PathBuf),
    /// Ran: the output, settings evaluated now, settings taken from the journal.
    Ran {
        /// The output file.
        path: PathBuf,
        /// Settings evaluated by this run.
        evaluated: usize,
        /// Settings taken from the journal.
        resumed: usize,
    },
}

/// Runs `items` (in parallel, rayon) through `eval`, calling `done` after each in
/// whatever order they finish; the results are in the order of `items`. The one code path
/// of every sweep's evaluation, in one process and in a shard.
pub fn run_items<I: Sync, T: Send>(
    items: &[I],
    eval: &(dyn Fn(&I) -> T + Sync),
    done: &(dyn Fn(&I, &T) + Sync),
) -> Vec<T> {
    items
        .par_iter()
        .map(|it| {
            let t = eval(it);
            done(it, &t);
            t
        })
        .collect()
}

/// Whether the file at `path` is a complete shard output of plan `hash`, shard `shard`
/// (then the shard is not run again).
pub fn shard_done(path: &Path, hash: &str, shard: Shard) -> bool {
    let Ok(text) = std::fs::read_to_string(path) else {
        return false;
    };
    let mut lines = text.lines();
    let head = lines
        .next()
        .and_then(|l| serde_json::from_str::<ShardHeader<serde::de::IgnoredAny>>(l).ok());
    let tail = text
        .lines()
        .last()
        .and_then(|l| serde_json::from_str::<EndLine>(l).ok());
    matches!((head, tail), (Some(h), Some(_)) if h.plan.hash == hash && h.shard == shard.to_string())
}

/// Reads a journal: the rows (raw lines and ids) of the shard whose header line is
/// `header_line`, each once; anything else (another plan, a torn last line) is dropped.
fn read_journal<R: Row>(
    path: &Path,
    header_line: &str,
    wanted: &std::collections::BTreeSet<u64>,
) -> Vec<(u64, String)> {
    let Ok(file) = std::fs::File::open(path) else {
        return Vec::new();
    };
    let mut lines = Lines::new(std::io::BufReader::new(file));
    match lines.next_raw() {
        Ok(Some((first, true))) if first == header_line => {}
        _ => return Vec::new(),
    }
    let mut seen = std::collections::BTreeSet::new();
    let mut rows = Vec::new();
    while let Ok(Some((line, complete))) = lines.next_raw() {
        if !complete {
            break;
        }
        let Ok(row) = serde_json::from_str::<R>(&line) else {
            continue;
        };
        let id = row.id();
        if wanted.contains(&id) && seen.insert(id) {
            rows.push((id, line));
        }
    }
    rows
}

/// Runs one shard: `items` are its settings, `eval` gives a setting's row (encoded with
/// [`encode_checked`]). Skips a shard whose output exists, resumes from the journal, writes
/// the output atomically and removes the journal. `progress` gets (done, total).
#[allow(clippy::too_many_arguments)]
pub fn run_shard<O, I, R>(
    header: &Header<O>,
    shard: Shard,
    items: &[I],
    dir: &Path,
    fmu_guid: &str,
    eval: &(dyn Fn(&I) -> Result<String, String> + Sync),
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<ShardRun, String>
where
    O: Serialize + DeserializeOwned + Clone,
    I: Item,
    R: Row,
{
    let start = std::time::Instant::now();
    std::fs::create_dir_all(dir).map_err(|e| format!("--out {}: {e}", dir.display()))?;
    let name = shard_file_name(&header.kind, &header.hash, shard);
    let out = dir.join(&name);
    if shard_done(&out, &header.hash, shard) {
        return Ok(ShardRun::AlreadyDone(out));
    }
    let head = ShardHeader {
        arm26_shard: SHARD_FORMAT,
        plan: header.clone(),
        shard: shard.to_string(),
        fmu_guid: fmu_guid.to_owned(),
        program: format!("arm26 {}", env!("CARGO_PKG_VERSION")),
    };
    let head_line = serde_json::to_string(&head).map_err(|e| e.to_string())?;
    let journal = dir.join(format!(".{name}.journal"));
    let wanted: std::collections::BTreeSet<u64> = items.iter().map(Item::id).collect();
    let kept = read_journal::<R>(&journal, &head_line, &wanted);
    // the journal again, with only its good rows, then appended to
    let mut text = head_line.clone() + "\n";
    for (_, line) in &kept {
        text.push_str(line);
        text.push('\n');
    }
    write_atomic(&journal, text.as_bytes(), false)?;
    let file = std::fs::OpenOptions::new()
        .append(true)
        .open(&journal)
        .map_err(|e| format!("cannot open {}: {e}", journal.display()))?;
    let file = Mutex::new(file);
    let done_ids: std::collections::BTreeSet<u64> = kept.iter().map(|(id, _)| *id).collect();
    let todo: Vec<I> = items
        .iter()
        .filter(|it| !done_ids.contains(&it.id()))
        .cloned()
        .collect();
    let total = items.len();
    let count = std::sync::atomic::AtomicUsize::new(kept.len());
    let failure: Mutex<Option<String>> = Mutex::new(None);
    let results = run_items(&todo, eval, &|_, row: &Result<String, String>| {
        let n = count.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
        if let Ok(line) = row {
            let written = file
                .lock()
                .map_err(|_| "poisoned".to_owned())
                .and_then(|mut f| {
                    f.write_all(format!("{line}\n").as_bytes())
                        .map_err(|e| e.to_string())
                });
            if let Err(e) = written {
                if let Ok(mut slot) = failure.lock() {
                    slot.get_or_insert(format!("cannot write {}: {e}", journal.display()));
                }
            }
        }
        progress(n, total);
    });
    drop(file);
    if let Some(e) = failure.into_inner().ok().flatten() {
        return Err(e);
    }
    let mut rows: Vec<(u64, String)> = kept.clone();
    for (it, r) in todo.iter().zip(results) {
        rows.push((it.id(), r.map_err(|e| format!("setting {}: {e}", it.id()))?));
    }
    rows.sort_by_key(|(id, _)| *id);
    let mut text = head_line + "\n";
    for (_, line) in &rows {
        text.push_str(line);
        text.push('\n');
    }
    let end = EndLine {
        end: ShardEnd {
            rows: rows.len() as u64,
            resumed: kept.len() as u64,
            wall_seconds: start.elapsed().as_secs_f64(),
        },
    };
    text.push_str(&serde_json::to_string(&end).map_err(|e| e.to_string())?);
    text.push('\n');
    write_atomic(&out, text.as_bytes(), true)?;
    let _ = std::fs::remove_file(&journal);
    Ok(ShardRun::Ran {
        path: out,
        evaluated: todo.len(),
        resumed: kept.len(),
    })
}

/// One shard's output, read by a merge.
#[derive(Debug)]
pub struct ShardFile<O, R> {
    /// Where it was read.
    pub path: PathBuf,
    /// Its header.
    pub header: ShardHeader<O>,
    /// Which shard.
    pub shard: Shard,
    /// Its rows.
    pub rows: Vec<R>,
    /// Its end line.
    pub end: ShardEnd,
}

/// A shard output found in a merge's folders, not yet decoded.
#[derive(Debug, Clone)]
pub struct Found {
    /// The file.
    pub path: PathBuf,
    /// The plan's kind.
    pub kind: String,
    /// The plan's hash.
    pub hash: String,
}

/// Every shard output (`*.jsonl` whose first line is a shard header) in `dirs`, sorted by
/// path; other files are passed over. A folder that does not exist, or that holds no shard
/// output, is an error naming it.
pub fn find_shards(dirs: &[PathBuf]) -> Result<Vec<Found>, String> {
    if dirs.is_empty() {
        return Err("--merge needs at least one folder of shard outputs".into());
    }
    let mut out = Vec::new();
    for d in dirs {
        let entries = std::fs::read_dir(d).map_err(|e| format!("--merge {}: {e}", d.display()))?;
        let mut here = Vec::new();
        for e in entries {
            let e = e.map_err(|e| format!("--merge {}: {e}", d.display()))?;
            let p = e.path();
            let name = e.file_name().to_string_lossy().into_owned();
            if name.starts_with('.') || !name.ends_with(".jsonl") || !p.is_file() {
                continue;
            }
            let Ok(f) = std::fs::File::open(&p) else {
                continue;
            };
            let Ok(Some(first)) = Lines::new(std::io::BufReader::new(f)).next_line() else {
                continue;
            };
            let Ok(probe) = serde_json::from_str::<Probe>(&first) else {
                continue;
            };
            if let (Some(_), Some(plan)) = (probe.arm26_shard, probe.plan) {
                here.push(Found {
                    path: p,
                    kind: plan.kind,
                    hash: plan.hash,
                });
            }
        }
        if here.is_empty() {
            let journals = unfinished(d);
            return Err(if journals.is_empty() {
                format!("--merge {}: no shard output in it", d.display())
            } else {
                format!(
                    "--merge {}: no finished shard output in it; unfinished: {}",
                    d.display(),
                    journals.join(", ")
                )
            });
        }
        out.extend(here);
    }
    out.sort_by(|a, b| a.path.cmp(&b.path));
    Ok(out)
}

/// Names of the unfinished shards (journals) in `dir`.
fn unfinished(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .filter_map(|e| {
            let n = e.file_name().to_string_lossy().into_owned();
            n.strip_prefix('.')
                .and_then(|n| n.strip_suffix(".journal"))
                .map(str::to_owned)
        })
        .collect();
    v.sort();
    v
}

/// Reads one shard output (streaming); errors name the file and line.
pub fn read_shard_file<O, R>(path: &Path) -> Result<ShardFile<O, R>, String>
where
    O: DeserializeOwned,
    R: Row,
{
    let at = |line: usize, why: String| format!("shard {} line {line}: {why}", path.display());
    let file = std::fs::File::open(path).map_err(|e| format!("shard {}: {e}", path.display()))?;
    let mut lines = Lines::new(std::io::BufReader::new(file));
    let first = lines
        .next_line()
        .map_err(|e| at(1, e))?
        .ok_or_else(|| format!("shard {}: empty file", path.display()))?;
    let header: ShardHeader<O> = serde_json::from_str(&first)
        .map_err(|e| at(1, format!("a malformed shard header ({e})")))?;
    if header.arm26_shard != SHARD_FORMAT {
        return Err(at(
            1,
            format!(
                "shard format {}, this program reads format {SHARD_FORMAT}",
                header.arm26_shard
            ),
        ));
    }
    let shard = Shard::parse(&header.shard).map_err(|e| at(1, e))?;
    let mut rows = Vec::new();
    let mut end = None;
    let mut n = 1;
    while let Some(line) = lines.next_line().map_err(|e| at(n + 1, e))? {
        n += 1;
        if end.is_some() {
            return Err(at(n, "a line after the end line".into()));
        }
        if line.starts_with("{\"end\"") {
            let e: EndLine = serde_json::from_str(&line)
                .map_err(|e| at(n, format!("a malformed end line ({e})")))?;
            end = Some(e.end);
            continue;
        }
        let r: R =
            serde_json::from_str(&line).map_err(|e| at(n, format!("a malformed row ({e})")))?;
        rows.push(r);
    }
    let end = end.ok_or_else(|| {
        format!(
            "shard {}: no end line (an incomplete file; run the shard again)",
            path.display()
        )
    })?;
    if end.rows != rows.len() as u64 {
        return Err(format!(
            "shard {}: {} rows, its end line says {}",
            path.display(),
            rows.len(),
            end.rows
        ));
    }
    Ok(ShardFile {
        path: path.to_path_buf(),
        header,
        shard,
        rows,
        end,
    })
}

/// The rows of `plan`, in plan order, from its shards: refuses a shard of another plan, a
/// missing or duplicated shard, shards of different counts, and a missing, duplicated or
/// foreign setting, naming it. `hint` is the command that runs a missing shard.
pub fn rows_of_plan<O, I, R>(
    plan: &Plan<O, I>,
    shards: Vec<ShardFile<O, R>>,
    hint: &str,
) -> Result<Vec<R>, String>
where
    O: Serialize + DeserializeOwned + Clone,
    I: Item,
    R: Row,
{
    let h = &plan.header;
    let what = format!("plan {} ({})", h.hash, h.kind);
    let Some(first) = shards.first() else {
        return Err(format!("{what}: no shard of it; run `{hint}`"));
    };
    let n = first.shard.n;
    for s in &shards {
        if s.header.plan.hash != h.hash {
            return Err(format!(
                "shard {}: of plan {}, not of {what}",
                s.path.display(),
                s.header.plan.hash
            ));
        }
        if s.shard.n != n {
            return Err(format!(
                "{what}: shards of {n} ({}) and of {} ({}) mixed; merge the shards of one split",
                first.path.display(),
                s.shard.n,
                s.path.display()
            ));
        }
    }
    let mut by_k: Vec<Option<&ShardFile<O, R>>> = vec![None; n];
    for s in &shards {
        if let Some(other) = by_k[s.shard.k - 1] {
            return Err(format!(
                "{what}: shard {} appears twice: {} and {}",
                s.shard,
                other.path.display(),
                s.path.display()
            ));
        }
        by_k[s.shard.k - 1] = Some(s);
    }
    let missing: Vec<usize> = (1..=n).filter(|k| by_k[k - 1].is_none()).collect();
    if let Some(&k) = missing.first() {
        let ids: Vec<String> = plan
            .items
            .iter()
            .enumerate()
            .filter(|(p, _)| p % n == k - 1)
            .take(5)
            .map(|(_, it)| it.id().to_string())
            .collect();
        let more = if missing.len() > 1 {
            format!(" (and {} more shards)", missing.len() - 1)
        } else {
            String::new()
        };
        return Err(format!(
            "{what}: shard {k}/{n} is missing{more} (settings {}{}); run `{hint} --shard {k}/{n}`",
            ids.join(", "),
            if plan.items.len() > 5 * n {
                ", …"
            } else {
                ""
            }
        ));
    }
    let first_id = h.first_id;
    let count = plan.items.len() as u64;
    let mut slots: Vec<Option<R>> = (0..plan.items.len()).map(|_| None).collect();
    let mut from: Vec<Option<PathBuf>> = vec![None; plan.items.len()];
    for s in shards {
        for r in s.rows {
            let id = r.id();
            if id < first_id || id >= first_id + count {
                return Err(format!(
                    "shard {}: setting {id} is not in {what} (ids {first_id}–{})",
                    s.path.display(),
                    first_id + count - 1
                ));
            }
            let p = (id - first_id) as usize;
            if !s.shard.holds(p) {
                return Err(format!(
                    "shard {}: setting {id} belongs to shard {}/{n}, not {}",
                    s.path.display(),
                    p % n + 1,
                    s.shard
                ));
            }
            if let Some(other) = &from[p] {
                return Err(format!(
                    "{what}: setting {id} appears twice: in {} and in {}",
                    other.display(),
                    s.path.display()
                ));
            }
            from[p] = Some(s.path.clone());
            slots[p] = Some(r);
        }
    }
    slots
        .into_iter()
        .enumerate()
        .map(|(p, r)| {
            r.ok_or_else(|| {
                format!(
                    "{what}: setting {} is missing from shard {}/{n}",
                    first_id + p as u64,
                    p % n + 1
                )
            })
        })
        .collect()
}

/// The FMU GUID shared by all `shards`; an error names two that differ.
pub fn common_guid<'a>(
    shards: impl IntoIterator<Item = (&'a Path, &'a str)>,
) -> Result<String, String> {
    let mut first: Option<(&Path, &str)> = None;
    for (p, g) in shards {
        match first {
            None => first = Some((p, g)),
            Some((q, h)) if h != g => {
                return Err(format!(
                    "shards of different FMUs: {} ran {h}, {} ran {g}",
                    q.display(),
                    p.display()
                ))
            }
            _ => {}
        }
    }
    Ok(first.map(|(_, g)| g.to_owned()).unwrap_or_default())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
    struct It {
        id: u64,
        x: f64,
    }
    impl Item for It {
        fn id(&self) -> u64 {
            self.id
        }
    }
    #[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
    struct Rw {
        id: u64,
        y: Real,
    }
    impl Row for Rw {
        fn id(&self) -> u64 {
            self.id
        }
    }

    fn scratch(tag: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("arm26-sweep-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).expect("scratch");
        d
    }

    #[test]
    fn reals_round_trip_exactly_nan_and_infinities_included() {
        for v in [
            0.1,
            -0.0,
            1e-310,
            f64::MAX,
            std::f64::consts::PI,
            1.0 / 3.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ] {
            let s = serde_json::to_string(&Real(v)).expect("encode");
            let back: Real = serde_json::from_str(&s).expect("decode");
            assert_eq!(back.0.to_bits(), v.to_bits(), "{v} as {s}");
        }
        let s = serde_json::to_string(&Real(f64::NAN)).expect("encode");
        assert_eq!(s, "\"NaN\"");
        assert!(serde_json::from_str::<Real>(&s).expect("decode").0.is_nan());
        assert!(serde_json::from_str::<Real>("\"nan\"").is_err());
        assert!(serde_json::from_str::<Real>("null").is_err());
        // the plain f64 of serde_json would lose these: the check refuses such rows
        #[derive(Serialize, Deserialize)]
        struct Plain {
            v: f64,
        }
        assert!(encode_checked(&Plain { v: f64::NAN }).is_err());
        assert!(encode_checked(&Plain { v: 0.1 }).is_ok());
    }

    #[test]
    fn shards_parse_and_split_the_plan_strided() {
        assert_eq!(Shard::parse("3/4"), Ok(Shard { k: 3, n: 4 }));
        for (bad, why) in [
            ("0/4", "K = 0 must be in [1, 4]"),
            ("5/4", "K = 5 must be in [1, 4]"),
            ("1/0", "N = 0 must be in"),
            ("x/4", "K \"x\" is not a whole number"),
            ("3", "expected K/N"),
            ("-1/4", "K \"-1\" is not"),
        ] {
            let e = Shard::parse(bad).unwrap_err();
            assert!(e.contains(why) && e.contains(bad), "{bad}: {e}");
        }
        let n = 10;
        let mut seen = vec![0; 23];
        for k in 1..=n {
            let s = Shard { k, n };
            for (p, c) in seen.iter_mut().enumerate() {
                if s.holds(p) {
                    *c += 1;
                }
            }
        }
        assert!(seen.iter().all(|&c| c == 1), "{seen:?}");
    }

    #[test]
    fn plans_hash_their_content_and_refuse_edits() {
        let d = scratch("plan");
        let items: Vec<It> = (0..7)
            .map(|k| It {
                id: 10 + k,
                x: 0.1 * k as f64,
            })
            .collect();
        let plan = Plan::new("test", vec![1.5f64], "c0ffee", None, 10, items).expect("plan");
        let p = d.join("plan.jsonl");
        plan.write(&p).expect("write");
        let back = Plan::<Vec<f64>, It>::read_shard(&p, &["test"], Shard::WHOLE).expect("read");
        assert_eq!(back, plan);
        let s2 =
            Plan::<Vec<f64>, It>::read_shard(&p, &["test"], Shard { k: 2, n: 3 }).expect("shard");
        assert_eq!(s2.items.iter().map(|i| i.id).collect::<Vec<_>>(), [11, 14]);
        assert_eq!(s2.items, plan.shard_items(Shard { k: 2, n: 3 }));
        // the same options give the same hash; others another
        let again =
            Plan::new("test", vec![1.5f64], "c0ffee", None, 10, plan.items.clone()).expect("plan");
        assert_eq!(again.header.hash, plan.header.hash);
        let other =
            Plan::new("test", vec![1.5f64], "beef", None, 10, plan.items.clone()).expect("plan");
        assert_ne!(other.header.hash, plan.header.hash);
        // an edited setting, a dropped line, a wrong kind, garbage: refused, named
        let text = std::fs::read_to_string(&p).expect("text");
        let edited = text.replace("\"x\":0.2", "\"x\":0.25");
        assert_ne!(edited, text);
        std::fs::write(&p, &edited).expect("edit");
        let e = Plan::<Vec<f64>, It>::read_shard(&p, &["test"], Shard::WHOLE).unwrap_err();
        assert!(e.contains("hashes to"), "{e}");
        let mut lines: Vec<&str> = text.lines().collect();
        lines.pop();
        std::fs::write(&p, lines.join("\n")).expect("truncate");
        let e = Plan::<Vec<f64>, It>::read_shard(&p, &["test"], Shard::WHOLE).unwrap_err();
        assert!(e.contains("6 settings, but its header says 7"), "{e}");
        std::fs::write(&p, &text).expect("restore");
        let e = Plan::<Vec<f64>, It>::read_shard(&p, &["other"], Shard::WHOLE).unwrap_err();
        assert!(e.contains("kind \"test\""), "{e}");
        std::fs::write(&p, "{\"arm26_plan\":1,\"kind\":\"test\"}\n{").expect("garbage");
        let e = Plan::<Vec<f64>, It>::read_shard(&p, &["test"], Shard::WHOLE).unwrap_err();
        assert!(e.contains("line 1: a malformed plan header"), "{e}");
        std::fs::write(&p, "hello\n").expect("garbage");
        assert!(plan_kind(&p).unwrap_err().contains("not a plan of arm26"));
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn a_shard_resumes_from_its_journal_and_a_merge_refuses_gaps_and_doubles() {
        let d = scratch("shard");
        let items: Vec<It> = (0..9).map(|k| It { id: k, x: k as f64 }).collect();
        let plan = Plan::new("test", 0u32, "c", None, 0, items).expect("plan");
        let eval = |it: &It| {
            encode_checked(&Rw {
                id: it.id,
                y: Real(it.x.sqrt() - 1.0 / it.x),
            })
        };
        let calls = std::sync::atomic::AtomicUsize::new(0);
        let counted = |it: &It| {
            calls.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            eval(it)
        };
        // an interrupted run of shard 1/2 left a journal with two rows and a torn line
        let s1 = Shard { k: 1, n: 2 };
        let head = ShardHeader {
            arm26_shard: SHARD_FORMAT,
            plan: plan.header.clone(),
            shard: s1.to_string(),
            fmu_guid: "g".into(),
            program: format!("arm26 {}", env!("CARGO_PKG_VERSION")),
        };
        let name = shard_file_name("test", &plan.header.hash, s1);
        let journal = d.join(format!(".{name}.journal"));
        let mut j = serde_json::to_string(&head).expect("head") + "\n";
        for id in [2u64, 0] {
            j += &(eval(&plan.items[id as usize]).expect("row") + "\n");
        }
        j += "{\"id\":4,\"y\":1.";
        std::fs::write(&journal, j).expect("journal");
        let run = run_shard::<u32, It, Rw>(
            &plan.header,
            s1,
            &plan.shard_items(s1),
            &d,
            "g",
            &counted,
            &|_, _| {},
        )
        .expect("run");
        assert_eq!(
            run,
            ShardRun::Ran {
                path: d.join(&name),
                evaluated: 3,
                resumed: 2
            }
        );
        assert_eq!(calls.load(std::sync::atomic::Ordering::Relaxed), 3);
        assert!(!journal.exists());
        // run again: nothing to do
        let again = run_shard::<u32, It, Rw>(
            &plan.header,
            s1,
            &plan.shard_items(s1),
            &d,
            "g",
            &counted,
            &|_, _| {},
        )
        .expect("again");
        assert_eq!(again, ShardRun::AlreadyDone(d.join(&name)));
        let load = |d: &Path| -> Result<Vec<Rw>, String> {
            let found = find_shards(&[d.to_path_buf()])?;
            let files = found
                .iter()
                .map(|f| read_shard_file::<u32, Rw>(&f.path))
                .collect::<Result<Vec<_>, _>>()?;
            rows_of_plan(&plan, files, "arm26 evaluate --plan P")
        };
        let e = load(&d).unwrap_err();
        assert!(
            e.contains("shard 2/2 is missing (settings 1, 3, 5, 7)"),
            "{e}"
        );
        let s2 = Shard { k: 2, n: 2 };
        run_shard::<u32, It, Rw>(
            &plan.header,
            s2,
            &plan.shard_items(s2),
            &d,
            "g",
            &eval,
            &|_, _| {},
        )
        .expect("shard 2");
        let rows = load(&d).expect("merge");
        let want: Vec<Rw> = plan
            .items
            .iter()
            .map(|it| serde_json::from_str(&eval(it).expect("row")).expect("row"))
            .collect();
        assert_eq!(rows.len(), 9);
        for (a, b) in rows.iter().zip(&want) {
            assert_eq!(a.id, b.id);
            assert_eq!(a.y.0.to_bits(), b.y.0.to_bits());
        }
        assert!(rows[0].y.0 == f64::NEG_INFINITY);
        // a copy of a shard in a second folder: refused, naming both
        let d2 = scratch("shard-copy");
        std::fs::copy(d.join(&name), d2.join(&name)).expect("copy");
        let found = find_shards(&[d.clone(), d2.clone()]).expect("found");
        let files = found
            .iter()
            .map(|f| read_shard_file::<u32, Rw>(&f.path))
            .collect::<Result<Vec<_>, _>>()
            .expect("read");
        let e = rows_of_plan(&plan, files, "x").unwrap_err();
        assert!(e.contains("shard 1/2 appears twice"), "{e}");
        // a setting edited into the wrong shard
        let p2 = d.join(shard_file_name("test", &plan.header.hash, s2));
        let t = std::fs::read_to_string(&p2).expect("read");
        std::fs::write(&p2, t.replacen("{\"id\":1,", "{\"id\":0,", 1)).expect("edit");
        let e = load(&d).unwrap_err();
        assert!(e.contains("setting 0 belongs to shard 1/2, not 2/2"), "{e}");
        std::fs::write(&p2, &t).expect("restore");
        // a truncated shard output (no end line): refused
        let lines: Vec<&str> = t.lines().collect();
        std::fs::write(&p2, lines[..lines.len() - 1].join("\n")).expect("cut");
        let e = load(&d).unwrap_err();
        assert!(e.contains("no end line"), "{e}");
        // a folder without shards, a missing folder
        let empty = scratch("shard-empty");
        assert!(find_shards(std::slice::from_ref(&empty))
            .unwrap_err()
            .contains("no shard output"));
        assert!(find_shards(&[empty.join("nope")])
            .unwrap_err()
            .contains("nope"));
        for x in [d, d2, empty] {
            let _ = std::fs::remove_dir_all(x);
        }
    }

    #[test]
    fn interned_strings_are_shared() {
        let a = intern("°/s").expect("a");
        let b = intern(&String::from("°/s")).expect("b");
        assert!(std::ptr::eq(a, b));
    }
}

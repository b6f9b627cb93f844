//! What every command shares: the failure type and its one-line message, the
//! mapping from an error's field path to the option a user typed, JSON output,
//! reading the files named on the command line, option values parsed by the
//! library's validators, and clap's own errors worded as one line.

use std::io::Write;

use serde::Serialize;
use wheel_polygon_core::error::{Error, Errors};
use wheel_polygon_core::limits::Limit;
use wheel_polygon_core::rotor::RotorModel;

/// A complaint for the user, already worded; the tool prints it on one line of
/// stderr after `wheel-polygon: ` and exits with status 2.
pub struct Failure(pub String);

impl Failure {
    pub fn new(message: impl Into<String>) -> Self {
        Failure(message.into())
    }
}

/// Errors a failure lists on its one line; the rest are counted.
pub const MAX_ERRORS: usize = 5;
/// Longest single message on the line, in characters (a value echoed back is
/// clipped by the validators already; this bounds anything else).
pub const MAX_MESSAGE_CHARS: usize = 800;

impl From<Errors> for Failure {
    fn from(e: Errors) -> Self {
        let n = e.0.len();
        let mut parts: Vec<String> = e.0.iter().take(MAX_ERRORS).map(option_message).collect();
        if n > MAX_ERRORS {
            parts.push(format!("… and {} more problems", n - MAX_ERRORS));
        }
        Failure(parts.join("; "))
    }
}

impl From<Error> for Failure {
    fn from(e: Error) -> Self {
        Failure(option_message(&e))
    }
}

/// Fields whose option carries another unit or name: the core checks the wheel's
/// eccentricity in m and the load in N, the options take mm and kN.
const RENAMED: [(&str, &str); 4] = [
    ("eccentricity_m", "eccentricity-mm"),
    ("wheel_load_n", "wheel-load-kn"),
    ("creep", "contact"),
    ("settle_revolutions", "revolutions"),
];

/// The files a command reads, by the field their reader names its errors with.
const FILES: [(&str, &str); 4] =
    [("profile", "profile file"), ("fleet", "fleet file"), ("records", "records file"), ("model", "model file")];

/// The long options (`--diameter-mm`) of the command being run with their help
/// text, set once by main before the command runs, so that a message names an
/// option only when the user could have typed it, and a value that is not a number
/// is answered with the option's help (its unit, range and default).
static OPTIONS: std::sync::OnceLock<Vec<(String, String)>> = std::sync::OnceLock::new();

/// Records the running command's long options and their help (main, before the command runs).
pub fn set_options(options: Vec<(String, String)>) {
    let _ = OPTIONS.set(options);
}

/// The help of the running command's option `--name`, if it has one.
fn help_of(name: &str) -> Option<&'static str> {
    let option = format!("--{name}");
    OPTIONS.get()?.iter().find(|(o, _)| *o == option).map(|(_, h)| h.as_str()).filter(|h| !h.is_empty())
}

/// "--name must be KIND, got 'TEXT'", with the option's help (its unit and range).
fn not_a(name: &str, kind: &str, text: &str) -> Failure {
    let got = wheel_polygon_core::limits::clip(text);
    match help_of(name) {
        Some(help) => Failure(format!("--{name} must be {kind}, got '{got}' (--{name}: {help})")),
        None => Failure(format!("--{name} must be {kind}, got '{got}'")),
    }
}

/// The option a field path names: `diameter_mm` → `--diameter-mm`,
/// `simulation.eccentricity_m` → `--eccentricity-mm`.
pub fn option_name(field: &str) -> String {
    let last = field.rsplit('.').next().unwrap_or(field);
    match RENAMED.iter().find(|(f, _)| *f == last) {
        Some((_, option)) => format!("--{option}"),
        None => format!("--{}", last.replace('_', "-")),
    }
}

/// "--diameter-mm: wheel diameter must be …" from a field-named error, when the
/// running command has that option; otherwise the field as the data names it: a
/// file's problems after the file ("profile file: line 3: …"), a model value by its
/// path in the model file ("disks[0].mass_kg: …"), a limit of the job itself by
/// its message alone. A failure that is not one input's names nothing.
pub fn option_message(e: &Error) -> String {
    let message = clip_message(&e.message);
    if e.field.is_empty() {
        return message;
    }
    let option = option_name(&e.field);
    match OPTIONS.get() {
        Some(options) if !options.iter().any(|(o, _)| *o == option) => {
            if let Some((_, file)) = FILES.iter().find(|(f, _)| *f == e.field) {
                format!("{file}: {message}")
            } else if e.field.contains(['[', '.']) {
                format!("{}: {message}", clip_message(&e.field))
            } else {
                message
            }
        }
        _ => format!("{option}: {message}"),
    }
}

/// A message cut to [`MAX_MESSAGE_CHARS`] characters with "…".
pub fn clip_message(text: &str) -> String {
    if text.chars().count() <= MAX_MESSAGE_CHARS {
        text.to_string()
    } else {
        let head: String = text.chars().take(MAX_MESSAGE_CHARS).collect();
        format!("{head}…")
    }
}

/// A file's problems prefixed with its path (the file, not an option, is at fault).
pub fn with_path(path: &str, e: Errors) -> Failure {
    let parts: Vec<String> = e.0.iter().map(|x| x.message.clone()).collect();
    Failure(format!("{path}: {}", parts.join("; ")))
}

/// Pretty JSON on stdout.
pub fn emit<T: Serialize>(value: &T) -> Result<(), Failure> {
    let text = serde_json::to_string_pretty(value).map_err(|e| Failure(format!("cannot write JSON: {e}")))?;
    print_line(&text);
    Ok(())
}

/// A value as JSON, to drop fields the command line leaves out of its answer.
pub fn to_json<T: Serialize>(value: &T) -> Result<serde_json::Value, Failure> {
    serde_json::to_value(value).map_err(|e| Failure(format!("cannot write JSON: {e}")))
}

/// One line on stdout; a closed pipe (`| head`) is not an error worth a message.
pub fn print_line(text: &str) {
    let _ = writeln!(std::io::stdout().lock(), "{text}");
}

/// The file a command-line argument names. The arguments reach the commands as
/// text (main.rs converts them, a byte that is not UTF-8 becoming U+FFFD), so a
/// name that does not exist as typed is looked up among the process's own
/// arguments: the one that converts to `typed` (or `--option=typed`) is the
/// file's true name, whatever its bytes.
fn file_path(typed: &str) -> std::path::PathBuf {
    let path = std::path::PathBuf::from(typed);
    if !typed.contains('\u{fffd}') || path.exists() {
        return path;
    }
    for arg in std::env::args_os().skip(1) {
        if arg.to_string_lossy() == typed {
            return arg.into();
        }
        #[cfg(unix)]
        {
            use std::os::unix::ffi::{OsStrExt, OsStringExt};
            let bytes = arg.as_bytes();
            if let Some(eq) = bytes.iter().position(|&b| b == b'=') {
                if bytes.starts_with(b"--") && String::from_utf8_lossy(&bytes[eq + 1..]) == typed {
                    return std::ffi::OsString::from_vec(bytes[eq + 1..].to_vec()).into();
                }
            }
        }
    }
    path
}

/// The bytes of the `what` file at `path` (`-`: standard input), at most `limit`
/// bytes: only `limit` + 1 bytes are ever read, so a 3 GB file or `/dev/zero` is
/// refused at once, with the limit. The error names `path` (prefixed by `label`,
/// the option that named the file, when there is one).
pub fn read_limited(label: &str, what: &str, path: &str, limit: usize) -> Result<Vec<u8>, Failure> {
    use std::io::Read;
    let name = if path == "-" { "standard input".to_string() } else { format!("'{path}'") };
    let fail = |m: String| Failure(format!("{label}{m}"));
    let mut bytes = Vec::new();
    let read = if path == "-" {
        std::io::stdin().lock().take(limit as u64 + 1).read_to_end(&mut bytes)
    } else {
        let p = file_path(path);
        if p.is_dir() {
            return Err(fail(format!("cannot read {what} file {name}: it is a folder")));
        }
        std::fs::File::open(&p).and_then(|f| f.take(limit as u64 + 1).read_to_end(&mut bytes))
    };
    read.map_err(|e| fail(format!("cannot read {what} file {name}: {e}")))?;
    if bytes.len() > limit {
        return Err(fail(format!(
            "the {what} file {name} is larger than {limit} bytes ({} MiB), the limit",
            format_mib(limit)
        )));
    }
    Ok(bytes)
}

fn format_mib(bytes: usize) -> String {
    let m = bytes as f64 / (1024.0 * 1024.0);
    if m.fract() == 0.0 { format!("{m:.0}") } else { format!("{m:.1}") }
}

/// The bytes of the `what` file (profile, fleet) named as `command`'s positional
/// argument (`-`: standard input), at most the tables' limit; the readers decode them.
pub fn read_text(command: &str, what: &str, path: Option<&str>) -> Result<(String, Vec<u8>), Failure> {
    let path = path.ok_or_else(|| Failure(format!("'{command}' needs a {what} file (a path, or - for standard input)")))?;
    let bytes = read_limited("", what, path, wheel_polygon_app::table::MAX_BYTES)?;
    Ok((path.to_string(), bytes))
}

/// The model file named as `command`'s positional argument (`-`: standard input), read and checked.
pub fn model(command: &str, path: Option<&str>) -> Result<RotorModel, Failure> {
    let path = path.ok_or_else(|| {
        Failure(format!("'{command}' needs a model file (wheel-polygon default-model > wheelset.json makes one)"))
    })?;
    let bytes = read_limited("", "model", path, wheel_polygon_core::limits::MAX_MODEL_FILE_BYTES)?;
    wheel_polygon_app::model_table::read_model_file(&bytes).map_err(|e| with_path(path, e))
}

/// A quantity `command` cannot do without, checked against its limit.
pub fn required(command: &str, name: &str, limit: &Limit, text: Option<&str>) -> Result<f64, Failure> {
    match text {
        Some(t) => Ok(limit.parse(name, t)?),
        None => Err(Failure(format!(
            "--{name} is missing: '{command}' needs the {} ({})",
            limit.what,
            limit.range_text()
        ))),
    }
}

/// A quantity with a default, checked against its limit when given.
pub fn optional(name: &str, limit: &Limit, text: Option<&str>, default: f64) -> Result<f64, Failure> {
    match text {
        Some(t) => Ok(limit.parse(name, t)?),
        None => Ok(default),
    }
}

/// A whole number whose range the application layer checks.
pub fn whole(name: &str, text: Option<&str>) -> Result<Option<usize>, Failure> {
    match text {
        Some(t) => t.trim().parse::<usize>().map(Some).map_err(|_| not_a(name, "a whole number", t)),
        None => Ok(None),
    }
}

/// "… (default: X)" for an option's help.
pub fn with_default(text: &str, default: impl std::fmt::Display) -> String {
    format!("{text} [default: {default}]")
}

/// clap's complaint about the command line as one line: an unknown option,
/// argument or command, a missing value and an option given twice in the tool's
/// own words, anything else as clap's first line without its "error: ", each
/// with a pointer to the help. `command` is the command typed, if any, and
/// `options` its long options.
pub fn clap_failure(e: &clap::Error, command: Option<&str>, options: &[String]) -> Failure {
    use clap::error::{ContextKind, ContextValue, ErrorKind};
    let context = |kind| match e.get(kind) {
        Some(ContextValue::String(s)) => Some(s.clone()),
        Some(ContextValue::Strings(v)) => v.first().cloned(),
        _ => None,
    };
    // "--diameter-mm <MM>" → "--diameter-mm"
    // (An option name echoed back is clipped: a 100 kB name is shown by its start.)
    let arg = context(ContextKind::InvalidArg).map(|a| wheel_polygon_core::limits::clip(a.split_whitespace().next().unwrap_or_default()));
    let hint = match command {
        Some(c) => format!("see wheel-polygon {c} --help"),
        None => "see wheel-polygon --help".to_string(),
    };
    let message = match (e.kind(), arg) {
        (ErrorKind::InvalidSubcommand, _) => match context(ContextKind::InvalidSubcommand) {
            Some(name) => format!("unknown command '{name}' ({}; {hint})", super::COMMANDS.join(", ")),
            None => first_line(e, &hint),
        },
        (ErrorKind::UnknownArgument, Some(a)) if a.starts_with('-') => {
            let a = a.split_once('=').map_or(a.as_str(), |(n, _)| n);
            match command {
                Some(c) if !options.is_empty() => format!("unknown option {a} for '{c}' (options: {}; {hint})", options.join(", ")),
                Some(c) => format!("unknown option {a} for '{c}' (it takes none; {hint})"),
                None => format!("unknown option {a} ({hint})"),
            }
        }
        (ErrorKind::UnknownArgument, Some(a)) => match command {
            Some(c) => format!("unexpected argument '{a}' for '{c}' ({hint})"),
            None => format!("unexpected argument '{a}' ({hint})"),
        },
        (ErrorKind::InvalidValue, Some(a)) if context(ContextKind::InvalidValue).is_none_or(|v| v.is_empty()) => {
            format!("{a}: a value is missing ({hint})")
        }
        (ErrorKind::ArgumentConflict, Some(a))
            if context(ContextKind::PriorArg).is_some_and(|p| p.split_whitespace().next() == Some(a.as_str())) =>
        {
            format!("{a} is given twice ({hint})")
        }
        _ => first_line(e, &hint),
    };
    Failure(message)
}

fn first_line(e: &clap::Error, hint: &str) -> String {
    let text = e.render().to_string();
    let line = text.lines().next().unwrap_or_default();
    let line = line.strip_prefix("error: ").unwrap_or(line);
    format!("{} ({hint})", clip_message(line))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fields_name_the_options_people_type() {
        assert_eq!(option_name("diameter_mm"), "--diameter-mm");
        assert_eq!(option_name("eccentricity_m"), "--eccentricity-mm");
        assert_eq!(option_name("simulation.wheel_load_n"), "--wheel-load-kn");
        assert_eq!(option_name("creep"), "--contact");
    }
}

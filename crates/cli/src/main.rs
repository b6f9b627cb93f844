//! The `wheel-polygon` command-line tool: the same application layer as the web
//! page, with JSON on stdout. Bad input gives one line on stderr naming the
//! option and its allowed range, and exit status 2; `--help` and `--version`
//! print to stdout with status 0.
//!
//! Options are read by clap as text and handed to the library's validators
//! (`wheel_polygon_core::limits`, the `app` modules), so every range message is the
//! one the page shows. One module per group of commands; `common` holds the
//! failure type, the JSON output, file reading and the wording of clap's errors.

mod calculator;
mod common;
mod measured;
mod wear;
mod track;
mod wheelset;

use std::ffi::OsString;
use std::io::Write;
use std::process::ExitCode;

use clap::error::ErrorKind;
use clap::{CommandFactory, Parser, Subcommand};

use common::Failure;

/// The commands, in the order `--help` lists them.
pub const COMMANDS: [&str; 16] = [
    "order",
    "plan-turning",
    "critical-speeds",
    "critical-diameters",
    "estimate-frequency",
    "default-model",
    "modes",
    "campbell",
    "calibrate",
    "default-track",
    "coupled-modes",
    "spectrum",
    "fleet",
    "transient",
    "wear",
    "wear-sweep",
];

/// Critical speeds and diameters of polygonal wheel wear, the wheelset's modes
/// and the polygons it wears (JSON on stdout)
#[derive(Parser)]
#[command(
    name = "wheel-polygon",
    bin_name = "wheel-polygon",
    version,
    after_help = after_help()
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

fn after_help() -> String {
    let d = wheel_polygon_app::calculator::CalculatorInput::default();
    format!(
        "Defaults follow the paper: f1 = {} Hz, a {} mm new wheel scrapped at {} mm.\n\
         Bad input: one line on stderr starting 'wheel-polygon: ', exit status 2.\n\
         'wheel-polygon COMMAND --help' describes a command's options, their units and defaults.",
        wheel_polygon_app::calculator::DEFAULT_FREQUENCY_HZ,
        d.diameter_new_mm,
        d.diameter_limit_mm
    )
}

#[derive(Subcommand)]
enum Command {
    /// Polygon order at one diameter and speed (N = π D f1 / v), the speeds to avoid and the wear to the next band
    Order(calculator::Order),
    /// Which diameter to turn a wheel to: candidates deeper than the minimum cut and their clear wear
    PlanTurning(calculator::PlanTurning),
    /// Speeds at which orders meet the constant frequency, for one diameter
    CriticalSpeeds(calculator::CriticalSpeeds),
    /// Diameters at which orders meet the constant frequency, for one speed
    CriticalDiameters(calculator::CriticalDiameters),
    /// The constant frequency f1 from field records of diameter, speed and order
    EstimateFrequency(calculator::EstimateFrequency),
    /// Print the paper's wheelset as a model file (JSON)
    DefaultModel,
    /// The wheelset's lowest modes at standstill or at a spin speed
    Modes(wheelset::Modes),
    /// Campbell diagram: the modes' frequencies over a range of spin speeds
    Campbell(wheelset::Campbell),
    /// Tune model-file values so a mode has a measured frequency (prints the tuned model)
    Calibrate(wheelset::Calibrate),
    /// Print the paper's section 5 track (two rails on fasteners) as a track file (JSON)
    DefaultTrack,
    /// The wheelsets on the flexible track: coupled modes, or the paper's Table 3 (--table3)
    CoupledModes(track::CoupledModes),
    /// The track's vertical point receptance (m/N) over frequency, mid-span or over a sleeper
    TrackReceptance(track::TrackReceptance),
    /// Order spectrum of a measured wheel profile, with bands and alarms
    Spectrum(measured::Spectrum),
    /// Risk of each wheel in a fleet table running on a critical line
    Fleet(measured::Fleet),
    /// The wheelset on the track at one speed: named peaks of the wheel's vertical displacement
    Transient(wear::Transient),
    /// The polygon the wheel wears at one speed
    Wear(wear::Wear),
    /// The wear prediction over a range of speeds
    WearSweep(wear::WearSweep),
}

fn run(command: Option<Command>) -> Result<(), Failure> {
    let Some(command) = command else {
        return Err(Failure(format!("no command given ({}; see --help)", COMMANDS.join(", "))));
    };
    match command {
        Command::Order(c) => c.run(),
        Command::PlanTurning(c) => c.run(),
        Command::CriticalSpeeds(c) => c.run(),
        Command::CriticalDiameters(c) => c.run(),
        Command::EstimateFrequency(c) => c.run(),
        Command::DefaultModel => wheelset::default_model(),
        Command::Modes(c) => c.run(),
        Command::Campbell(c) => c.run(),
        Command::Calibrate(c) => c.run(),
        Command::DefaultTrack => track::default_track(),
        Command::CoupledModes(c) => c.run(),
        Command::TrackReceptance(c) => c.run(),
        Command::Spectrum(c) => c.run(),
        Command::Fleet(c) => c.run(),
        Command::Transient(c) => c.run(),
        Command::Wear(c) => c.run(),
        Command::WearSweep(c) => c.run(),
    }
}

/// The long options (`--diameter-mm`) of the command named `name`, without
/// `--help`, each with its help text.
fn long_options(name: Option<&str>) -> Vec<(String, String)> {
    let cli = Cli::command();
    name.and_then(|n| cli.find_subcommand(n))
        .map(|c| {
            c.get_arguments()
                .filter_map(|a| Some((a.get_long()?, a.get_help().map(|h| h.to_string()).unwrap_or_default())))
                .filter(|(l, _)| *l != "help")
                .map(|(l, h)| (format!("--{l}"), h))
                .collect()
        })
        .unwrap_or_default()
}

/// clap's error as the tool's one line, naming the command typed and its options.
fn parse_failure(e: &clap::Error, args: &[String]) -> Failure {
    let cli = Cli::command();
    let command = args.get(1).and_then(|name| cli.find_subcommand(name));
    let options: Vec<String> = long_options(args.get(1).map(String::as_str)).into_iter().map(|(o, _)| o).collect();
    common::clap_failure(e, command.map(|c| c.get_name()), &options)
}

fn main() -> ExitCode {
    // Arguments as text, whatever their encoding, with the tool's own name first.
    let args: Vec<String> = std::iter::once("wheel-polygon".to_string())
        .chain(std::env::args_os().skip(1).map(|a: OsString| a.to_string_lossy().into_owned()))
        .collect();
    let result = match Cli::try_parse_from(&args) {
        Ok(cli) => {
            // A message names an option only when the command typed has it.
            common::set_options(long_options(args.get(1).map(String::as_str)));
            run(cli.command)
        }
        Err(e) if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) => {
            // Help and version go to stdout.
            let _ = e.print();
            Ok(())
        }
        Err(e) => Err(parse_failure(&e, &args)),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure(msg)) => {
            // One line, whatever the message holds.
            let _ = writeln!(std::io::stderr(), "wheel-polygon: {}", msg.replace('\n', " "));
            ExitCode::from(2)
        }
    }
}

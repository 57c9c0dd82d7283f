//! `harris-hdl`: the command line. It parses and dispatches; each command
//! lives in its module under `src/cli/`.

mod cli;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "harris-hdl",
    version,
    about = "Stream-based Harris corner detector: bit-exact model and rust-hdl hardware"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Detect the corners of one image.
    Detect(cli::detect::DetectArgs),
    /// Write the Verilog of a top level, its Quartus project and a testbench.
    Export(cli::export::ExportArgs),
    /// Synthesise with yosys for Cyclone V and report the area (Table III).
    Area(cli::area::AreaArgs),
    /// Measure the speed of an engine.
    Bench(cli::bench::BenchArgs),
    /// Repeatability and pruning on the Oxford sets (Tables I and II).
    Eval(cli::eval::EvalArgs),
    /// Estimate dynamic power from switching activity (Table IV).
    Power(cli::power::PowerArgs),
    /// Post-route Fmax on the open ECP5 flow (yosys, nextpnr), per seed.
    Timing(cli::timing::TimingArgs),
}

/// clap's message folded into one line.
fn one_line(err: &clap::Error) -> String {
    err.render()
        .to_string()
        .lines()
        .map(str::trim)
        .filter(|l| {
            !l.is_empty() && !l.starts_with("For more information") && !l.starts_with("Usage:")
        })
        .collect::<Vec<_>>()
        .join(" ")
}

fn main() -> ExitCode {
    // Output into a pipe whose reader has gone (`harris-hdl ... | head`)
    // ends the process quietly, as it does a C tool, instead of making
    // `println!` panic. Files are written whole or not at all (`src/io.rs`).
    #[cfg(unix)]
    // SAFETY: restores the default action of one signal before any thread starts.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => {
            let _ = e.print();
            return ExitCode::SUCCESS;
        }
        Err(e) if e.kind() == clap::error::ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            // No command: the usage, as clap formats it.
            let _ = e.print();
            return ExitCode::from(2);
        }
        Err(e) => {
            eprintln!("harris-hdl: {}", one_line(&e).trim_start_matches("error: "));
            return ExitCode::from(2);
        }
    };
    let result = match &cli.command {
        Command::Detect(args) => cli::detect::run(args),
        Command::Export(args) => cli::export::run(args),
        Command::Area(args) => cli::area::run(args),
        Command::Bench(args) => cli::bench::run(args),
        Command::Eval(args) => cli::eval::run(args),
        Command::Power(args) => cli::power::run(args),
        Command::Timing(args) => cli::timing::run(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("harris-hdl: {e:#}");
            ExitCode::FAILURE
        }
    }
}

//! Entry point: parse the command line, run, and map errors to exit codes
//! (1 other, 2 invalid input, 3 numerical blow-up, 4 output I/O).

use clap::Parser;
use washout::cli::Cli;

fn main() {
    let cli = Cli::parse();
    match washout::app::run(cli) {
        Ok(()) => {}
        Err(e) => {
            eprintln!("error: {}", washout::app::one_line(&e));
            std::process::exit(washout::app::exit_code(&e));
        }
    }
}

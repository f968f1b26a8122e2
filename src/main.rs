//! Entry point: parse the command line, run, and map errors to exit codes
//! (1 other, 2 invalid input, 3 numerical blow-up, 4 output I/O, 130 interrupted).

use washout::cli::Cli;

fn main() {
    let cli = Cli::from_args(std::env::args_os());
    match washout::app::run(cli) {
        Ok(()) => {}
        Err(e) => {
            let code = washout::app::exit_code(&e);
            let prefix = if code == washout::interrupt::EXIT_CODE {
                ""
            } else {
                "error: "
            };
            eprintln!("{prefix}{}", washout::app::one_line(&e));
            std::process::exit(code);
        }
    }
}

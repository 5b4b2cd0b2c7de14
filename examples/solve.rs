//! `cargo run --release --example solve -- V0 THETA0_DEG K G [--at THETA_DEG,THETA_DEG,...]`
//!
//! Prints one JSON object (the schema of `projectile_widget::solution`). Bad
//! input exits with status 2 and a message on stderr naming the parameter.

use projectile_widget::solution::solve;
use std::process::ExitCode;

const USAGE: &str = "usage: solve V0 THETA0_DEG K G [--at THETA_DEG,THETA_DEG,...]";

fn number(name: &str, text: &str) -> Result<f64, String> {
    text.trim()
        .parse::<f64>()
        .map_err(|_| format!("{name} must be a number, got {text:?}"))
}

fn run(args: &[String]) -> Result<String, String> {
    let mut positional = Vec::new();
    let mut at = Vec::new();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        if a == "--at" {
            let list = it.next().ok_or("--at needs a list of angles in degrees")?;
            for (i, item) in list.split(',').enumerate() {
                at.push(number(&format!("at[{i}]"), item)?);
            }
        } else if a == "-h" || a == "--help" {
            return Err(USAGE.to_string());
        } else {
            positional.push(a.as_str());
        }
    }
    let names = ["v0", "theta0", "k", "g"];
    if positional.len() != names.len() {
        return Err(format!(
            "expected 4 numbers (V0 THETA0_DEG K G), got {}\n{USAGE}",
            positional.len()
        ));
    }
    let mut v = [0.0; 4];
    for (slot, (name, text)) in v.iter_mut().zip(names.iter().zip(&positional)) {
        *slot = number(name, text)?;
    }
    let solution = solve(v[0], v[1], v[2], v[3], &at).map_err(|e| e.to_string())?;
    serde_json::to_string(&solution).map_err(|e| format!("cannot serialise: {e}"))
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(json) => {
            println!("{json}");
            ExitCode::SUCCESS
        }
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::from(2)
        }
    }
}

//! `cargo run --release --example solve -- V0 THETA0_DEG K [G] [--NAME VALUE ...] [--at THETA_DEG,...]`
//!
//! Prints one JSON object (the schema of `projectile_widget::solution`). The
//! positional numbers are the schema's parameters in order (those not
//! required may be left out); any parameter can also be given by name, as
//! `--g 1.62`. Bad input exits with status 2 and a message on stderr naming
//! the parameter.

use projectile_widget::physics::{Launch, Models};
use projectile_widget::schema::{Param, Values};
use projectile_widget::solution::Solution;
use std::process::ExitCode;

fn usage() -> String {
    let names: Vec<String> = Param::ALL
        .iter()
        .map(|p| {
            let s = p.spec();
            let n = s.name.to_uppercase();
            if s.required {
                n
            } else {
                format!("[{n}]")
            }
        })
        .collect();
    format!(
        "usage: solve {} [--NAME VALUE ...] [--at THETA_DEG,THETA_DEG,...]",
        names.join(" ")
    )
}

fn number(name: &str, text: &str) -> Result<f64, String> {
    text.trim()
        .parse::<f64>()
        .map_err(|_| format!("{name} must be a number, got {text:?}"))
}

/// What a run asks for: a JSON answer, or the usage text.
enum Outcome {
    Json(String),
    Help,
}

fn run(args: &[String]) -> Result<Outcome, String> {
    let mut values = Values::defaults();
    let mut given = [false; Param::COUNT];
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
            return Ok(Outcome::Help);
        } else if a == "--" {
            // the end of the options (`cargo run --example solve -- -- 120 ...`)
        } else if let Some(name) = a.strip_prefix("--") {
            let p =
                Param::from_name(name).ok_or_else(|| format!("unknown option {a}\n{}", usage()))?;
            let text = it.next().ok_or_else(|| format!("{a} needs a value"))?;
            values[p] = number(name, text)?;
            given[p as usize] = true;
        } else {
            positional.push(a.as_str());
        }
    }
    if positional.len() > Param::COUNT {
        return Err(format!(
            "too many numbers: {}\n{}",
            positional.len(),
            usage()
        ));
    }
    for (p, text) in Param::ALL.iter().zip(&positional) {
        if given[*p as usize] {
            return Err(format!(
                "{} is given twice (by name and by position)",
                p.name()
            ));
        }
        values[*p] = number(p.name(), text)?;
        given[*p as usize] = true;
    }
    if let Some(p) = Param::ALL
        .iter()
        .find(|p| p.spec().required && !given[**p as usize])
    {
        return Err(format!("{} is required\n{}", p.name(), usage()));
    }
    let launch = Launch::from_values(values).map_err(|e| e.to_string())?;
    let solution = Solution::of(&Models::new(&launch), &at).map_err(|e| e.to_string())?;
    serde_json::to_string(&solution)
        .map(Outcome::Json)
        .map_err(|e| format!("cannot serialise: {e}"))
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(Outcome::Json(json)) => {
            println!("{json}");
            ExitCode::SUCCESS
        }
        Ok(Outcome::Help) => {
            println!("{}", usage());
            ExitCode::SUCCESS
        }
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::from(2)
        }
    }
}

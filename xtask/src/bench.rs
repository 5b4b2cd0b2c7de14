//! `cargo xtask bench [--port N] [--browser]`: the native criterion benches
//! (which also write docs/work-precision.svg), then the browser bench
//! (tests/e2e/bench.mjs) against dist/ served on 127.0.0.1:N (0, the default,
//! picks a free port). `--browser` runs only the browser bench.

use std::process::Command;

use crate::util::{self, Result};
use crate::{dist, serve, tools};

/// The options of `cargo xtask bench`.
#[derive(Debug, Default, PartialEq)]
pub struct Options {
    /// The port dist/ is served on for the browser bench (0: any free one).
    pub port: u16,
    /// Skip `cargo bench` (and so the work-precision diagram).
    pub browser_only: bool,
}

/// Parses `[--port N | --port=N] [--browser]`.
pub fn parse(args: &[String]) -> Result<Options> {
    let mut options = Options::default();
    let mut args = args.iter();
    while let Some(arg) = args.next() {
        let port = match arg.as_str() {
            "--browser" => {
                options.browser_only = true;
                continue;
            }
            "--port" => args.next().ok_or("--port needs a value")?.as_str(),
            other => match other.strip_prefix("--port=") {
                Some(value) => value,
                None => return Err(format!("unexpected argument `{other}`").into()),
            },
        };
        options.port = port
            .parse()
            .map_err(|_| format!("--port must be a whole number from 0 to 65535, got `{port}`"))?;
    }
    Ok(options)
}

pub fn bench(options: &Options) -> Result<()> {
    if !options.browser_only {
        util::run(util::cargo().args(["bench", "-p", "projectile-widget"]))?;
    }

    let root = util::root();
    if !root.join("tests/e2e/bench.mjs").is_file() {
        println!("note: tests/e2e/bench.mjs does not exist; skipping the browser bench");
        return Ok(());
    }
    let browser = tools::ensure_chromium()?;
    tools::ensure_node_modules(&root.join("tests/e2e"))?;
    dist::dist()?;
    let (addr, _handle) = serve::spawn(dist::dist_dir(), options.port)?;
    let base_url = format!("http://{addr}/");
    println!("Serving dist/ at {base_url} for the browser bench");
    let mut node = Command::new("node");
    node.arg("tests/e2e/bench.mjs")
        .current_dir(&root)
        .env("BASE_URL", &base_url)
        .env("CHROMIUM", &browser.chromium);
    util::run(&mut node)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn parses_the_port_and_the_browser_flag() {
        assert_eq!(parse(&[]).unwrap(), Options::default());
        let o = parse(&args(&["--port", "8123", "--browser"])).unwrap();
        assert_eq!((o.port, o.browser_only), (8123, true));
        assert_eq!(parse(&args(&["--port=9000"])).unwrap().port, 9000);
        assert!(parse(&args(&["--port"])).is_err());
        assert!(parse(&args(&["--port", "70000"])).is_err());
        assert!(parse(&args(&["--fast"])).is_err());
    }
}

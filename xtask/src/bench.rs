//! `cargo xtask bench`: native criterion benches, then the browser bench
//! script if it exists.

use std::process::Command;

use crate::test::run_node_against_dist;
use crate::util::{self, Result};

pub fn bench() -> Result<()> {
    util::run(util::cargo().args(["bench", "-p", "projectile-widget"]))?;

    if !util::root().join("tests/e2e/bench.mjs").is_file() {
        println!("note: tests/e2e/bench.mjs does not exist; skipping the browser bench");
        return Ok(());
    }
    let mut node = Command::new("node");
    node.arg("tests/e2e/bench.mjs");
    run_node_against_dist(node)
}

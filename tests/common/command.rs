//! Running the `beamplan` binary as a user does, in a scratch directory.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

/// A fresh, empty directory for one test, under cargo's temporary directory for tests.
pub fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs `beamplan args` in `dir`: the exit status and what it wrote to stderr.
pub fn beamplan_in(dir: &Path, args: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_beamplan"))
        .current_dir(dir)
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

/// Runs `beamplan args` here: the exit status, its standard output as JSON when it
/// succeeded (`null` otherwise), and what it wrote to stderr.
pub fn beamplan_json(args: &[&str]) -> (i32, serde_json::Value, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_beamplan"))
        .args(args)
        .output()
        .unwrap();
    let code = out.status.code().unwrap();
    let json = if code == 0 {
        serde_json::from_slice(&out.stdout).unwrap()
    } else {
        serde_json::Value::Null
    };
    (code, json, String::from_utf8(out.stderr).unwrap())
}

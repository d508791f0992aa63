//! Generative tests of hostile input, as the fuzzing that found these classes of defect:
//! thousands of mutated scene files and flag combinations, each asserting no panic, an
//! exit status in {0, 1, 2}, an exit-2 message that names a key or flag, and earlier
//! outputs untouched whenever the run failed (exit 2). Output paths are hostile too:
//! device nodes the test makes (a null and a full device), symbolic links (to a file, to
//! a device, to a FIFO, to nothing), a FIFO, a socket, a block device node, a directory,
//! and the command's own scene or path file; every one of them must keep its kind, the
//! scene its text, and no temporary file may be left. A run that finds no path (exit 1)
//! has produced an answer: its path file says `solved: false`, as the contract's readers
//! (and the OMPL peer) expect. Then one regression test per class.

mod common;

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};

use beamplan::cli::{Ended, run};
use beamplan::planning::PlanRequest;
use beamplan::scene::{Scene, SceneError};
use common::command::scratch;
use rand::seq::IndexedRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Numbers a hostile user types.
const EXTREMES: [&str; 22] = [
    "1e308",
    "-1e308",
    "1e155",
    "1e100",
    "-1e100",
    "1e-300",
    "-1e-300",
    "0.0",
    "-0.0",
    "nan",
    "inf",
    "-inf",
    "9223372036854775807",
    "-9223372036854775808",
    "18446744073709551615",
    "1e12",
    "0.999999",
    "1e-7",
    "1e-9",
    "-1.0",
    "7.0",
    "1.5707963",
];

fn shipped_texts() -> Vec<(String, String)> {
    let mut paths: Vec<PathBuf> = std::fs::read_dir("scenes")
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    paths.sort();
    paths
        .iter()
        .map(|p| (p.display().to_string(), std::fs::read_to_string(p).unwrap()))
        .collect()
}

/// One random edit of a scene file's text.
fn mutate(text: &str, rng: &mut ChaCha8Rng) -> String {
    let numbers: Vec<(usize, usize)> = {
        let bytes = text.as_bytes();
        let mut spans = Vec::new();
        let mut i = 0;
        while i < bytes.len() {
            if bytes[i].is_ascii_digit() {
                let start = i;
                while i < bytes.len()
                    && (bytes[i].is_ascii_digit() || matches!(bytes[i], b'.' | b'e' | b'-'))
                {
                    i += 1;
                }
                spans.push((start, i));
            } else {
                i += 1;
            }
        }
        spans
    };
    let lines: Vec<&str> = text.lines().collect();
    match rng.random_range(0..8) {
        // A number replaced by an extreme one.
        0..=2 if !numbers.is_empty() => {
            let &(a, b) = numbers.choose(rng).unwrap();
            format!(
                "{}{}{}",
                &text[..a],
                EXTREMES.choose(rng).unwrap(),
                &text[b..]
            )
        }
        // An array grown or shrunk.
        3 => {
            let mut out = text.to_string();
            if let Some(close) = out.find(']') {
                let extra = [", 99.0", ", \"junk\", true", ", 1.0, 2.0", ""]
                    .choose(rng)
                    .unwrap();
                out.insert_str(close, extra);
            }
            if rng.random_bool(0.3) {
                out = out.replacen(", 0.0]", "]", 1);
            }
            out
        }
        // A line dropped or doubled.
        4 => {
            let k = rng.random_range(0..lines.len());
            let mut out: Vec<&str> = lines.clone();
            if rng.random_bool(0.5) {
                out.remove(k);
            } else {
                out.insert(k, lines[k]);
            }
            out.join("\n")
        }
        // A string value changed, or a key renamed.
        5 => {
            let from = [
                "\"koh-liu\"",
                "\"rrt-connect\"",
                "extensible = false",
                "length",
                "delta",
            ];
            let to = [
                "\"elastica\"",
                "\"a-star\"",
                "extensible = true",
                "lenght",
                "deltas",
            ];
            let k = rng.random_range(0..from.len());
            format!("{}\n[object]\nmodel = {}", text, to[k]).replace(from[k], to[k])
        }
        // The file cut short.
        6 => text[..rng.random_range(0..text.len())].to_string(),
        // A wide deformation range, a huge polygon coordinate, or many samples.
        _ => {
            let extra = [
                "delta = [-1.0, 0.4]",
                "phi = [-2.0, 2.0]",
                "samples = 9223372036854775807",
                "radius = 1e300",
                "held = \"both\"",
                "span = [0.3, 2.0]",
                "branch = \"lower\"",
                "forbid_self_contact = true",
            ];
            text.replacen(
                "[object]",
                &format!("[object]\n{}", extra.choose(rng).unwrap()),
                1,
            )
        }
    }
}

/// A loaded scene's error names where it is wrong: a key with its line, or TOML's own
/// message with its line and column.
fn names_a_place(error: &SceneError) -> bool {
    match error {
        SceneError::Invalid { key, line, .. } => !key.is_empty() && *line > 0,
        SceneError::Syntax { message, .. } => message.contains("line") || message.contains("key"),
        SceneError::Read { .. } | SceneError::NotRegular { .. } | SceneError::TooLarge { .. } => {
            false
        }
    }
}

#[test]
fn ten_thousand_scene_mutants_load_or_fail_with_a_named_key_and_never_panic() {
    let texts = shipped_texts();
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let (mut loaded, mut planned) = (0, 0);
    for i in 0..10_000 {
        let (name, text) = texts.choose(&mut rng).unwrap();
        let mut mutant = mutate(text, &mut rng);
        if rng.random_bool(0.3) {
            mutant = mutate(&mutant, &mut rng);
        }
        let parsed = catch_unwind(|| Scene::parse(Path::new("mutant.toml"), &mutant))
            .unwrap_or_else(|_| panic!("loading a mutant of {name} panicked:\n{mutant}"));
        match parsed {
            Err(e) => assert!(names_a_place(&e), "{e}\n{mutant}"),
            Ok(scene) => {
                loaded += 1;
                // Every so often, plan it for a moment: nothing derived may overflow.
                if i % 25 == 0 {
                    let request = PlanRequest {
                        time_limit: 0.01,
                        ..scene.request()
                    };
                    catch_unwind(AssertUnwindSafe(|| scene.plan(&request, None)))
                        .unwrap_or_else(|_| {
                            panic!("planning a mutant of {name} panicked:\n{mutant}")
                        })
                        .unwrap();
                    planned += 1;
                }
            }
        }
    }
    assert!(
        loaded > 1_000 && planned > 20,
        "{loaded} loaded, {planned} planned"
    );
}

/// Output files a run may write, with the text they start with.
struct Sentinels {
    dir: PathBuf,
}

impl Sentinels {
    const FILES: [&'static str; 4] = ["out.json", "out.rrd", "out.csv", "out.svg"];

    fn new(dir: PathBuf) -> Sentinels {
        for f in Self::FILES {
            std::fs::write(dir.join(f), format!("earlier {f}")).unwrap();
        }
        Sentinels { dir }
    }

    fn path(&self, f: &str) -> String {
        self.dir.join(f).display().to_string()
    }

    /// Every earlier output as it was, and no temporary file left.
    fn untouched(&self) -> Result<(), String> {
        for f in Self::FILES {
            let now = std::fs::read_to_string(self.dir.join(f)).unwrap_or_default();
            if now != format!("earlier {f}") {
                return Err(format!("{f} was replaced"));
            }
        }
        for entry in std::fs::read_dir(&self.dir).unwrap() {
            let name = entry.unwrap().file_name().to_string_lossy().into_owned();
            if name.contains(".tmp-") {
                return Err(format!("temporary file {name} left"));
            }
        }
        Ok(())
    }

    /// After a run that found no path: the path file, if replaced, says so; no temporary
    /// file is left.
    fn unsolved_or_untouched(&self) -> Result<(), String> {
        let text = std::fs::read_to_string(self.dir.join("out.json")).unwrap_or_default();
        if text != "earlier out.json" {
            let file: serde_json::Value =
                serde_json::from_str(&text).map_err(|e| format!("path file: {e}"))?;
            if file["solved"] != false || file["waypoints"] != serde_json::json!([]) {
                return Err(format!("an unsolved run wrote {file}"));
            }
        }
        for entry in std::fs::read_dir(&self.dir).unwrap() {
            let name = entry.unwrap().file_name().to_string_lossy().into_owned();
            if name.contains(".tmp-") {
                return Err(format!("temporary file {name} left"));
            }
        }
        Ok(())
    }

    fn restore(&self) {
        for f in Self::FILES {
            std::fs::write(self.dir.join(f), format!("earlier {f}")).unwrap();
        }
    }
}

/// A random command line of some command, from pools of extreme values; with `special`,
/// output paths are sometimes special files (devices, links, a FIFO, a socket, a
/// directory, the scene itself) and the scene is sometimes the special files' copy.
fn command_line(
    rng: &mut ChaCha8Rng,
    out: &Sentinels,
    special: Option<&SpecialFiles>,
) -> Vec<String> {
    let output = |rng: &mut ChaCha8Rng, name: &str| -> String {
        match special {
            Some(special) if rng.random_bool(0.25) => {
                special.hostile().choose(rng).unwrap().display().to_string()
            }
            _ => out.path(name),
        }
    };
    let number = |rng: &mut ChaCha8Rng| -> String {
        if rng.random_bool(0.6) {
            EXTREMES.choose(rng).unwrap().to_string()
        } else {
            format!("{}", rng.random_range(-2.0..2.0))
        }
    };
    let scenes = [
        "scenes/wall-gap.toml",
        "scenes/fig11-open.toml",
        "scenes/extensible-slot.toml",
        "scenes/robot-window.toml",
        "scenes/parallel-grippers.toml",
        "missing.toml",
    ];
    let scene = match special {
        Some(special) if rng.random_bool(0.15) => special.scene.display().to_string(),
        _ => scenes.choose(rng).unwrap().to_string(),
    };
    let mut args = vec!["beamplan".to_string()];
    let command = [
        "shape", "shape", "check", "plan", "plan", "render", "bench", "ik",
    ]
    .choose(rng)
    .unwrap()
    .to_string();
    args.push(command.clone());
    let flag = |args: &mut Vec<String>, name: &str, value: String| {
        args.push(format!("--{name}"));
        args.push(value);
    };
    match command.as_str() {
        "shape" => {
            for name in ["length", "delta", "phi"] {
                if rng.random_bool(0.95) {
                    let v = number(rng);
                    flag(&mut args, name, v);
                }
            }
            if rng.random_bool(0.3) {
                let v = ["2", "1", "0", "100000", "18446744073709551615", "x"]
                    .choose(rng)
                    .unwrap();
                flag(&mut args, "samples", v.to_string());
            }
            if rng.random_bool(0.3) {
                let m = ["cubic", "koh-liu", "elastica", "spline"]
                    .choose(rng)
                    .unwrap();
                flag(&mut args, "model", m.to_string());
            }
            if rng.random_bool(0.2) {
                let v = number(rng);
                flag(&mut args, "span", v);
            }
            for switch in ["--extensible", "--json", "--uniform-arc-length"] {
                if rng.random_bool(0.4) {
                    args.push(switch.into());
                }
            }
            // Contacts: supports (some coincident, outside the span, with bad sides) or
            // a surface.
            while rng.random_bool(0.25) {
                let side = ["", ",below", ",above", ",left"].choose(rng).unwrap();
                let support = format!("{},{}{side}", number(rng), number(rng));
                flag(&mut args, "support", support);
            }
            if rng.random_bool(0.15) {
                let surface = ["flat", "circle:0.5", "circle:-1", "circle:nan", "round"]
                    .choose(rng)
                    .unwrap();
                flag(&mut args, "surface", surface.to_string());
                if rng.random_bool(0.5) {
                    let side = ["below", "above", "under"].choose(rng).unwrap();
                    flag(&mut args, "surface-side", side.to_string());
                }
            }
        }
        "check" => args.push(scene),
        "ik" => {
            let modules = ["0", "1", "11", "2000", "100001", "x"].choose(rng).unwrap();
            flag(&mut args, "modules", modules.to_string());
            if rng.random_bool(0.7) {
                for name in ["delta", "phi"] {
                    if rng.random_bool(0.9) {
                        let v = number(rng);
                        flag(&mut args, name, v);
                    }
                }
            } else {
                let t = format!("{},{},{}", number(rng), number(rng), number(rng));
                flag(&mut args, "target", t);
            }
            for (name, p) in [("length", 0.3), ("module-length", 0.3)] {
                if rng.random_bool(p) {
                    let v = number(rng);
                    flag(&mut args, name, v);
                }
            }
            if rng.random_bool(0.3) {
                let m = ["cubic", "elastica", "koh-liu"].choose(rng).unwrap();
                flag(&mut args, "model", m.to_string());
            }
            if rng.random_bool(0.5) {
                args.push("--extensible".into());
            }
            if rng.random_bool(0.2) {
                let v = number(rng);
                flag(&mut args, "joint-limit", v);
            }
            args.push("--json".into());
        }
        "plan" | "bench" => {
            args.push(scene);
            // Short runs: every limit is small (no limit at all is `tests/cli.rs`'s).
            let limit = ["0.001", "0.005", "0.01", "0.02", "nan", "-1", "0"]
                .choose(rng)
                .unwrap();
            flag(&mut args, "time-limit", limit.to_string());
            if rng.random_bool(0.3) {
                let v = ["0", "1", "18446744073709551615", "-1", "x"]
                    .choose(rng)
                    .unwrap();
                flag(&mut args, "seed", v.to_string());
            }
            if rng.random_bool(0.3) {
                let m = ["lazy", "discrete", "certified", "exact"]
                    .choose(rng)
                    .unwrap();
                flag(&mut args, "motion-check", m.to_string());
            }
            if rng.random_bool(0.2) {
                let v = number(rng);
                flag(&mut args, "range", v);
            }
            if rng.random_bool(0.3) {
                let p = ["rrt", "prm", "rrt-star", "two-stage", "a-star"]
                    .choose(rng)
                    .unwrap();
                flag(
                    &mut args,
                    if command == "plan" {
                        "planner"
                    } else {
                        "planners"
                    },
                    p.to_string(),
                );
            }
            if command == "plan" {
                if rng.random_bool(0.5) {
                    let path = output(rng, "out.json");
                    flag(&mut args, "json", path);
                }
                if rng.random_bool(0.3) {
                    let path = output(rng, "out.rrd");
                    flag(&mut args, "rrd", path);
                    if rng.random_bool(0.3) {
                        let n = ["0", "1", "11", "10001", "x"].choose(rng).unwrap();
                        flag(&mut args, "record-chain", n.to_string());
                    }
                }
                if rng.random_bool(0.1) {
                    flag(
                        &mut args,
                        "connect",
                        ["not a url", "rerun+http://127.0.0.1:1/nope"]
                            .choose(rng)
                            .unwrap()
                            .to_string(),
                    );
                }
                if rng.random_bool(0.1) {
                    flag(&mut args, "json", "/no/such/dir/out.json".into());
                }
            } else {
                let runs = ["1", "2", "0", "18446744073709551615", "100001"]
                    .choose(rng)
                    .unwrap();
                flag(&mut args, "runs", runs.to_string());
                let jobs = ["1", "2", "0", "100000"].choose(rng).unwrap();
                flag(&mut args, "jobs", jobs.to_string());
                if rng.random_bool(0.5) {
                    let path = output(rng, "out.csv");
                    flag(&mut args, "csv", path);
                }
                if rng.random_bool(0.2) {
                    let path = output(rng, "out.json");
                    flag(&mut args, "json", path);
                }
            }
        }
        _ => {
            args.push(scene);
            if rng.random_bool(0.7) {
                let mut paths = vec!["missing.json".to_string(), "scenes/wall-gap.toml".into()];
                if let Some(special) = special {
                    // A path file that an output may name too (through its link).
                    paths.push(special.linked_file.display().to_string());
                }
                let p = paths.choose(rng).unwrap().clone();
                flag(&mut args, "path", p);
            }
            let path = output(rng, "out.svg");
            flag(&mut args, "svg", path);
            if rng.random_bool(0.5) {
                let g = ["0", "8", "1000", "1001", "18446744073709551615"]
                    .choose(rng)
                    .unwrap();
                flag(&mut args, "ghosts", g.to_string());
            }
        }
    }
    args
}

fn run_caught(args: &[String]) -> Ended {
    catch_unwind(|| run(args.iter().cloned())).unwrap_or_else(|_| panic!("panicked: {args:?}"))
}

#[test]
fn ten_thousand_command_lines_end_in_0_1_or_2_and_keep_earlier_outputs() {
    let out = Sentinels::new(scratch("hostile-flags"));
    let special = SpecialFiles::new(&out.dir);
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let mut codes = [0usize; 3];
    for _ in 0..10_000 {
        let args = command_line(&mut rng, &out, Some(&special));
        let ended = run_caught(&args);
        assert!(ended.code <= 2, "{args:?}: exit {}", ended.code);
        codes[ended.code as usize] += 1;
        if ended.code == 2 {
            let message = ended.message.clone().unwrap_or_default();
            assert!(
                ["--", "`", "'", ".toml", ".json", ".svg", ".rrd", ".csv"]
                    .iter()
                    .any(|needle| message.contains(needle)),
                "{args:?}: the message names no flag, key or file: {message}"
            );
        }
        match ended.code {
            2 => out
                .untouched()
                .unwrap_or_else(|e| panic!("{args:?} (exit 2): {e}")),
            1 => out
                .unsolved_or_untouched()
                .unwrap_or_else(|e| panic!("{args:?} (exit 1): {e}")),
            _ => {}
        }
        special
            .intact_after(&args)
            .unwrap_or_else(|e| panic!("{args:?} (exit {}): {e}", ended.code));
        std::fs::write(&special.scene, &special.scene_text).unwrap();
        out.restore();
    }
    assert!(codes.iter().all(|&c| c > 50), "exit codes {codes:?}");
}

/// A run killed by a signal leaves its outputs' earlier files and no temporary file.
#[test]
fn a_killed_run_leaves_earlier_outputs_and_no_temporary_files() {
    use std::process::Command;
    let dir = scratch("hostile-killed");
    let out = Sentinels::new(dir.clone());
    let scene = dir.join("enclosed.toml");
    std::fs::write(&scene, common::scenes::enclosed_goal_text()).unwrap();
    for signal in ["TERM", "INT", "HUP"] {
        let child = Command::new(env!("CARGO_BIN_EXE_beamplan"))
            .args(["plan", scene.to_str().unwrap(), "--time-limit", "20"])
            .args([
                "--json",
                &out.path("out.json"),
                "--rrd",
                &out.path("out.rrd"),
            ])
            .spawn()
            .unwrap();
        std::thread::sleep(std::time::Duration::from_millis(700));
        let status = Command::new("kill")
            .args([format!("-{signal}"), child.id().to_string()])
            .status()
            .unwrap();
        assert!(status.success());
        let output = child.wait_with_output().unwrap();
        assert!(!output.status.success(), "{signal}");
        out.untouched()
            .unwrap_or_else(|e| panic!("SIG{signal}: {e}"));
    }
}

/// One case per class the fuzzing found, as a user would type it.
#[test]
fn each_class_of_hostile_input_is_a_clear_error_or_a_safe_answer() {
    let dir = scratch("hostile-classes");
    let write = |name: &str, from: &str, to: &str| {
        let text = std::fs::read_to_string("scenes/wall-gap.toml").unwrap();
        assert!(text.contains(from), "{from}");
        let path = dir.join(name);
        std::fs::write(&path, text.replacen(from, to, 1)).unwrap();
        path.display().to_string()
    };
    let expect = |args: &[&str], code: u8, needle: &str| {
        let mut all = vec!["beamplan".to_string()];
        all.extend(args.iter().map(|s| s.to_string()));
        let ended = run_caught(&all);
        assert_eq!(ended.code, code, "{args:?}: {:?}", ended.message);
        if !needle.is_empty() {
            let message = ended.message.unwrap_or_default();
            assert!(message.contains(needle), "{args:?}: {message}");
        }
    };
    // Overflowing derived quantities.
    let huge_bounds = write(
        "b.toml",
        "[[0.0, 0.0], [4.0, 3.0]]",
        "[[-1e308, 0.0], [1e308, 3.0]]",
    );
    expect(&["check", &huge_bounds], 2, "`workspace.bounds`");
    let huge_delta = write("d.toml", "delta = [-0.5, 0.5]", "delta = [-1e308, 1e308]");
    expect(&["plan", &huge_delta], 2, "`object.delta`");
    let spinning = write("t.toml", "goal = [2.6, 1.5, 0.0", "goal = [2.6, 1.5, 1e100");
    let ended = run_caught(&[
        "beamplan".into(),
        "plan".into(),
        spinning,
        "--time-limit".into(),
        "0.2".into(),
    ]);
    assert!(ended.code <= 2, "{ended:?}");
    let tiny = write("l.toml", "length = 1.0", "length = 1e-300");
    expect(&["check", &tiny], 2, "`object.length`");
    // Deformation ranges beyond what the object can take.
    let wide = write("w.toml", "delta = [-0.5, 0.5]", "delta = [-1.0, 0.4]");
    expect(&["plan", &wide], 2, "`object.delta`");
    let turned = write("p.toml", "phi = [-1.0, 1.0]", "phi = [-2.0, 1.0]");
    expect(&["plan", &turned], 2, "`object.phi`");
    // Unbounded counts.
    let many = write(
        "s.toml",
        "radius = 0.01",
        "radius = 0.01\nsamples = 9223372036854775807",
    );
    expect(&["check", &many], 2, "`object.samples`");
    expect(
        &[
            "shape",
            "--length",
            "1",
            "--delta",
            "0",
            "--phi",
            "0",
            "--samples",
            "1000000000000",
        ],
        2,
        "--samples",
    );
    expect(
        &[
            "render",
            "scenes/wall-gap.toml",
            "--svg",
            "/tmp/x.svg",
            "--ghosts",
            "18446744073709551615",
        ],
        2,
        "--ghosts",
    );
    expect(
        &[
            "bench",
            "scenes/wall-gap.toml",
            "--runs",
            "18446744073709551615",
        ],
        2,
        "--runs",
    );
    expect(
        &["bench", "scenes/wall-gap.toml", "--jobs", "100000"],
        2,
        "--jobs",
    );
    expect(
        &[
            "bench",
            "scenes/wall-gap.toml",
            "--seed",
            "18446744073709551615",
            "--runs",
            "3",
        ],
        2,
        "--seed",
    );
    // Resolutions too fine to mean anything, and the time limit bounding the command.
    let fine = write("r.toml", "resolution = 0.01", "resolution = 1e-9");
    expect(&["check", &fine], 2, "`planner.resolution`");
    let open = std::fs::read_to_string("scenes/fig11-open.toml").unwrap();
    let finest = dir.join("f.toml");
    let coarse = open.lines().find(|l| l.starts_with("resolution")).unwrap();
    std::fs::write(&finest, open.replace(coarse, "resolution = 1e-6")).unwrap();
    let started = std::time::Instant::now();
    let ended = run_caught(&[
        "beamplan".into(),
        "plan".into(),
        finest.display().to_string(),
        "--time-limit".into(),
        "0.5".into(),
    ]);
    let elapsed = started.elapsed().as_secs_f64();
    assert!(ended.code <= 1, "{ended:?}");
    // A run that ignored the limit would check states 1e-6 apart for minutes; no load
    // makes one that heeds it take this long.
    assert!(elapsed < 60.0, "took {elapsed} s for a 0.5 s limit");
    // Over-long arrays are errors, not truncated.
    let long = write(
        "a.toml",
        "start = [0.4, 1.5, 0.0, 0.3, 0.5]",
        "start = [0.4, 1.5, 0.0, 0.3, 0.5, 99.0]",
    );
    expect(&["check", &long], 2, "`query.start`");
    let corner = write(
        "c.toml",
        "[[0.0, 0.0], [4.0, 3.0]]",
        "[[0.0, 0.0, 1.0], [4.0, 3.0]]",
    );
    expect(&["check", &corner], 2, "`workspace.bounds`");
    let halves = write(
        "h.toml",
        "half_extents = [0.05, 0.675] }",
        "half_extents = [0.05, 0.675, 1.0] }",
    );
    expect(&["check", &halves], 2, "half_extents");
    // A huge rotated rectangle covering the start is refused, not missed.
    let cover = write(
        "o.toml",
        "[[obstacles]]",
        "[[obstacles]]\nrectangle = { center = [1.0, 1.0], half_extents = [1e155, 1e155], angle = 0.3 }\n[[obstacles]]",
    );
    expect(&["plan", &cover], 2, "half_extents");
    // Shapes near the reach of the object converge or are typed errors; outputs finite.
    expect(
        &[
            "shape", "--length", "1", "--delta", "0.999999", "--phi", "1", "--json",
        ],
        0,
        "",
    );
    expect(
        &[
            "shape",
            "--length",
            "1e-5",
            "--delta",
            "9.9999e-06",
            "--phi",
            "0",
            "--json",
        ],
        0,
        "",
    );
    expect(
        &[
            "shape", "--length", "1e-170", "--delta", "0", "--phi", "0", "--json",
        ],
        2,
        "length",
    );
    // An invalid start is exit 2 in bench as in plan, and replaces no earlier output.
    let blocked = write("i.toml", "start = [0.4, 1.5", "start = [2.0, 0.5");
    expect(&["bench", &blocked, "--runs", "1"], 2, "start");
    let out = Sentinels::new(dir.clone());
    expect(
        &[
            "plan",
            &blocked,
            "--json",
            &out.path("out.json"),
            "--rrd",
            &out.path("out.rrd"),
        ],
        2,
        "start",
    );
    out.untouched().unwrap();
    // A path file that cannot be written (missing directory) leaves no new recording.
    expect(
        &[
            "plan",
            "scenes/wall-gap.toml",
            "--json",
            "/no/such/dir/p.json",
            "--rrd",
            &out.path("out.rrd"),
        ],
        2,
        "p.json",
    );
    out.untouched().unwrap();
    // A bad viewer address leaves no temporary file.
    expect(
        &[
            "plan",
            "scenes/wall-gap.toml",
            "--rrd",
            &out.path("out.rrd"),
            "--connect",
            "not a url",
        ],
        2,
        "not a url",
    );
    out.untouched().unwrap();
}

/// The full device: every write to it fails with ENOSPC.
fn full_device() -> std::fs::File {
    std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap()
}

/// A failed write to standard output or standard error is exit 2, never a panic (101):
/// with a message on standard error when only standard output failed.
#[test]
fn a_failed_stdout_write_exits_2_without_panic() {
    use std::process::{Command, Stdio};
    let beamplan = || Command::new(env!("CARGO_BIN_EXE_beamplan"));
    for args in [
        &["--help"][..],
        &["--version"],
        &["plan", "scenes/wall-gap.toml"],
        &["check", "scenes/wall-gap.toml"],
        &["shape", "--length", "1", "--delta", "0.1", "--phi", "0.2"],
    ] {
        let out = beamplan()
            .args(args)
            .stdout(full_device())
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.contains("cannot write to standard output") && !err.contains("panicked"),
            "{args:?}: {err}"
        );
    }
    // Standard error full: the error message cannot be shown, the status still says 2.
    for args in [
        &["check", "missing.toml"][..],
        &["plan", "missing.toml"],
        &[
            "render",
            "scenes/wall-gap.toml",
            "--svg",
            "/no/such/dir/x.svg",
        ],
        &["bench", "missing.toml"],
        &["ik", "--modules", "0"],
    ] {
        let out = beamplan()
            .args(args)
            .stdout(Stdio::null())
            .stderr(full_device())
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
    }
    // A reader that stops early is not a failure.
    let mut child = beamplan()
        .args(["--help"])
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    assert_eq!(child.wait().unwrap().code(), Some(0));
}

/// Runs `beamplan args` in a child process and waits for it, killing it (and failing)
/// only if it is still running after two minutes: a watchdog against a run that blocks
/// forever, far above any load's slowdown of a run that returns at once.
fn beamplan_watched(args: &[&str]) -> (i32, String) {
    use std::process::{Command, Stdio};
    let mut child = Command::new(env!("CARGO_BIN_EXE_beamplan"))
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let started = std::time::Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            let mut err = String::new();
            std::io::Read::read_to_string(&mut child.stderr.take().unwrap(), &mut err).unwrap();
            return (status.code().unwrap(), err);
        }
        if started.elapsed().as_secs() > 120 {
            let _ = child.kill();
            panic!("{args:?} still blocks after two minutes");
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
}

/// Creates a FIFO at `path`.
fn mkfifo(path: &Path) {
    use std::os::unix::ffi::OsStrExt;
    let c = std::ffi::CString::new(path.as_os_str().as_bytes()).unwrap();
    // SAFETY: a valid C string.
    assert_eq!(
        unsafe { libc::mkfifo(c.as_ptr(), 0o644) },
        0,
        "mkfifo {path:?}"
    );
}

/// A scene or path file that is a FIFO with no writer is refused from its metadata, at
/// once, instead of blocking on the open; so are a directory and a character device
/// (`/dev/zero` would be read until memory runs out).
#[test]
fn a_fifo_scene_is_refused_without_blocking() {
    let dir = scratch("hostile-fifo-input");
    let fifo = dir.join("scene.toml");
    mkfifo(&fifo);
    let fifo = fifo.to_str().unwrap();
    let link = dir.join("link.toml");
    std::os::unix::fs::symlink(fifo, &link).unwrap();
    let link = link.to_str().unwrap();
    let svg = dir.join("out.svg");
    let svg = svg.to_str().unwrap();
    for (args, what) in [
        (&["check", fifo][..], "a FIFO (named pipe)"),
        (&["plan", fifo], "a FIFO (named pipe)"),
        (&["bench", fifo, "--runs", "1"], "a FIFO (named pipe)"),
        (&["check", link], "a FIFO (named pipe)"),
        (&["render", fifo, "--svg", svg], "a FIFO (named pipe)"),
        (&["check", "/dev/zero"], "a character device"),
        (&["check", "/tmp"], "a directory"),
    ] {
        let (code, err) = beamplan_watched(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(
            err.contains(&format!(
                "cannot read the scene file {}: it is {what}, not a regular file",
                args[1]
            )),
            "{args:?}: {err}"
        );
    }
    let (code, err) = beamplan_watched(&[
        "render",
        "scenes/wall-gap.toml",
        "--path",
        fifo,
        "--svg",
        svg,
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains(&format!(
            "cannot use the path file {fifo}: it is a FIFO (named pipe), not a regular file"
        )),
        "{err}"
    );
    assert!(!Path::new(svg).exists());
}

/// A scene or path file over the 64 MiB cap is refused from its size, before it is read
/// (the file here is sparse: nothing is written to the disk).
#[test]
fn a_scene_over_the_size_cap_is_refused() {
    let dir = scratch("hostile-size-cap");
    let big = dir.join("big.toml");
    let file = std::fs::File::create(&big).unwrap();
    file.set_len(beamplan::scene::MAX_INPUT_BYTES + 1).unwrap();
    let big = big.to_str().unwrap();
    let ended = run_caught(&["beamplan".into(), "check".into(), big.into()]);
    assert_eq!(ended.code, 2);
    let message = ended.message.unwrap();
    assert!(
        message.contains(&format!(
            "cannot read the scene file {big}: it is larger than the 67108864 bytes (64 MiB)"
        )),
        "{message}"
    );
    match Scene::load(Path::new(big)) {
        Err(SceneError::TooLarge { size, cap, .. }) => {
            assert_eq!((size, cap), (67108865, 67108864));
        }
        other => panic!("{other:?}"),
    }
    let svg = dir.join("out.svg").display().to_string();
    let ended = run_caught(&[
        "beamplan".into(),
        "render".into(),
        "scenes/wall-gap.toml".into(),
        "--path".into(),
        big.into(),
        "--svg".into(),
        svg.clone(),
    ]);
    assert_eq!(ended.code, 2);
    assert!(ended.message.unwrap().contains(&format!(
        "cannot use the path file {big}: it is larger than"
    )),);
    assert!(!Path::new(&svg).exists());
    // At the cap, the file is read (and is not TOML: a syntax error, not a size error).
    file.set_len(beamplan::scene::MAX_INPUT_BYTES).unwrap();
    assert!(matches!(
        Scene::load(Path::new(big)),
        Err(SceneError::Syntax { .. })
    ));
}

/// Special files for output-path tests, made in `dir` by the test itself: character
/// devices made with mknod (the null and full devices, 1:3 and 1:7), a block device node
/// (never opened), a FIFO, a socket, a directory, symbolic links to a regular file, to a
/// device, to a FIFO and to nothing, and a copy of a scene (an input).
struct SpecialFiles {
    dir: PathBuf,
    null: PathBuf,
    full: PathBuf,
    block: Option<PathBuf>,
    fifo: PathBuf,
    socket: PathBuf,
    _listener: std::os::unix::net::UnixListener,
    subdir: PathBuf,
    link_file: PathBuf,
    linked_file: PathBuf,
    link_null: PathBuf,
    link_fifo: PathBuf,
    dangling: PathBuf,
    scene: PathBuf,
    scene_text: String,
}

/// `mknod path` of a device `(major, minor)` of type `kind` (`libc::S_IFCHR` or
/// `libc::S_IFBLK`); false when not permitted.
fn mknod(path: &Path, kind: libc::mode_t, (major, minor): (u32, u32)) -> bool {
    use std::os::unix::ffi::OsStrExt;
    let c = std::ffi::CString::new(path.as_os_str().as_bytes()).unwrap();
    // SAFETY: a valid C string.
    let made = unsafe { libc::mknod(c.as_ptr(), kind | 0o666, libc::makedev(major, minor)) };
    if made != 0 {
        let e = std::io::Error::last_os_error();
        assert_eq!(e.raw_os_error(), Some(libc::EPERM), "mknod {path:?}: {e}");
    }
    made == 0
}

fn kind_of(path: &Path) -> &'static str {
    use std::os::unix::fs::FileTypeExt;
    match std::fs::symlink_metadata(path) {
        Err(_) => "absent",
        Ok(m) if m.file_type().is_symlink() => "symlink",
        Ok(m) if m.file_type().is_char_device() => "char",
        Ok(m) if m.file_type().is_block_device() => "block",
        Ok(m) if m.file_type().is_fifo() => "fifo",
        Ok(m) if m.file_type().is_socket() => "socket",
        Ok(m) if m.is_dir() => "dir",
        Ok(_) => "file",
    }
}

impl SpecialFiles {
    fn new(dir: &Path) -> SpecialFiles {
        // Device names unique to the test, so that tests running at once in this process
        // do not see each other's temporary files (`.beamplan-NAME.tmp-PID`).
        let tag = dir.file_name().unwrap().to_string_lossy().into_owned();
        let dir = dir.join("special");
        std::fs::create_dir_all(&dir).unwrap();
        // Device nodes of our own; where creating one is not permitted (EPERM: not root,
        // or a user namespace), the system's /dev/null and /dev/full stand in.
        let null = dir.join(format!("null-device-{tag}"));
        let null = if mknod(&null, libc::S_IFCHR, (1, 3)) {
            null
        } else {
            PathBuf::from("/dev/null")
        };
        let full = dir.join(format!("full-device-{tag}"));
        let full = if mknod(&full, libc::S_IFCHR, (1, 7)) {
            full
        } else {
            PathBuf::from("/dev/full")
        };
        // A block device node (loop0's numbers); beamplan must refuse it without opening.
        let block = dir.join("block-device");
        let block = mknod(&block, libc::S_IFBLK, (7, 0)).then_some(block);
        let fifo = dir.join("fifo");
        mkfifo(&fifo);
        let socket = dir.join("socket");
        let listener = std::os::unix::net::UnixListener::bind(&socket).unwrap();
        let subdir = dir.join("subdir");
        std::fs::create_dir(&subdir).unwrap();
        let linked_file = dir.join("linked-file.json");
        std::fs::write(&linked_file, "earlier linked file").unwrap();
        let link_file = dir.join("link-to-file.json");
        std::os::unix::fs::symlink(&linked_file, &link_file).unwrap();
        let link_null = dir.join("link-to-device");
        std::os::unix::fs::symlink(&null, &link_null).unwrap();
        let link_fifo = dir.join("link-to-fifo");
        std::os::unix::fs::symlink(&fifo, &link_fifo).unwrap();
        let dangling = dir.join("dangling.json");
        std::os::unix::fs::symlink(dir.join("nowhere.json"), &dangling).unwrap();
        let scene = dir.join("scene.toml");
        let scene_text = std::fs::read_to_string("scenes/wall-gap.toml").unwrap();
        std::fs::write(&scene, &scene_text).unwrap();
        SpecialFiles {
            dir,
            null,
            full,
            block,
            fifo,
            socket,
            _listener: listener,
            subdir,
            link_file,
            linked_file,
            link_null,
            link_fifo,
            dangling,
            scene,
            scene_text,
        }
    }

    /// Paths an output flag may be given, none of them a plain regular file.
    fn hostile(&self) -> Vec<&Path> {
        let mut all = vec![
            self.null.as_path(),
            &self.full,
            &self.fifo,
            &self.socket,
            &self.subdir,
            &self.link_file,
            &self.link_null,
            &self.link_fifo,
            &self.dangling,
            &self.scene,
        ];
        all.extend(self.block.as_deref());
        all
    }

    /// Every special file as it was made, the scene unchanged, no temporary file left
    /// here or (for the devices' recordings) in the temporary directory.
    fn intact(&self) -> Result<(), String> {
        self.intact_after(&[])
    }

    /// As [`SpecialFiles::intact`], after the command line `args`: the scene copy must be
    /// unchanged when it was the command's input (else an output may replace it).
    fn intact_after(&self, args: &[String]) -> Result<(), String> {
        let scene_is_input =
            args.is_empty() || args.get(2) == Some(&self.scene.display().to_string());
        let mut expect = vec![
            (&self.null, "char"),
            (&self.full, "char"),
            (&self.fifo, "fifo"),
            (&self.socket, "socket"),
            (&self.subdir, "dir"),
            (&self.link_file, "symlink"),
            (&self.linked_file, "file"),
            (&self.link_null, "symlink"),
            (&self.link_fifo, "symlink"),
            (&self.dangling, "symlink"),
            (&self.scene, "file"),
        ];
        if let Some(block) = &self.block {
            expect.push((block, "block"));
        }
        for (path, kind) in expect {
            if kind_of(path) != kind {
                return Err(format!(
                    "{} is now {}, not {kind}",
                    path.display(),
                    kind_of(path)
                ));
            }
        }
        if kind_of(&self.dir.join("nowhere.json")) != "absent" {
            return Err("a file was created through the dangling link".into());
        }
        if std::fs::read_dir(&self.subdir).unwrap().next().is_some() {
            return Err("a file was written into the directory".into());
        }
        if scene_is_input && std::fs::read_to_string(&self.scene).unwrap() != self.scene_text {
            return Err("the scene was overwritten".into());
        }
        let devices: Vec<String> = [&self.null, &self.full]
            .iter()
            .map(|d| {
                format!(
                    ".beamplan-{}.tmp-",
                    d.file_name().unwrap().to_string_lossy()
                )
            })
            .collect();
        for dir in [self.dir.clone(), std::env::temp_dir()] {
            for entry in std::fs::read_dir(&dir).unwrap() {
                let name = entry.unwrap().file_name().to_string_lossy().into_owned();
                let ours = devices.iter().any(|d| name.starts_with(d.as_str()));
                if ours || (dir == self.dir && name.contains(".tmp-")) {
                    return Err(format!("temporary file {name} left in {}", dir.display()));
                }
            }
        }
        Ok(())
    }
}

/// Runs the command line `args` (without the program's name) in this process.
fn cli(args: &[&str]) -> Ended {
    let mut all = vec!["beamplan".to_string()];
    all.extend(args.iter().map(|s| s.to_string()));
    run_caught(&all)
}

/// The names of the temporary files (`.NAME.tmp-PID`) in `dir`.
fn temporaries_in(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains(".tmp-"))
        .collect()
}

/// A pseudo-terminal: the device a test can read back what beamplan wrote into it in
/// place (a real character device, as /dev/pts/N is). Raw mode, so the bytes are as
/// written.
struct Pty {
    master: std::fs::File,
    slave: PathBuf,
}

impl Pty {
    fn open() -> Pty {
        use std::os::fd::FromRawFd;
        // SAFETY: plain libc calls on the descriptor they return; checked below.
        unsafe {
            let fd = libc::posix_openpt(libc::O_RDWR | libc::O_NOCTTY);
            assert!(fd >= 0, "posix_openpt: {}", std::io::Error::last_os_error());
            assert_eq!(libc::grantpt(fd), 0);
            assert_eq!(libc::unlockpt(fd), 0);
            let mut name = [0 as libc::c_char; 128];
            assert_eq!(libc::ptsname_r(fd, name.as_mut_ptr(), name.len()), 0);
            let slave = std::ffi::CStr::from_ptr(name.as_ptr())
                .to_string_lossy()
                .into_owned();
            let master = std::fs::File::from_raw_fd(fd);
            // Raw mode on the terminal side: no newline translation.
            let s = libc::open(name.as_ptr(), libc::O_RDWR | libc::O_NOCTTY);
            assert!(s >= 0);
            let mut t: libc::termios = std::mem::zeroed();
            assert_eq!(libc::tcgetattr(s, &mut t), 0);
            libc::cfmakeraw(&mut t);
            assert_eq!(libc::tcsetattr(s, libc::TCSANOW, &t), 0);
            libc::close(s);
            Pty {
                master,
                slave: PathBuf::from(slave),
            }
        }
    }

    /// Runs `beamplan args` (with `{pty}` standing for the terminal's path) in a child,
    /// reading everything it writes into the terminal: the exit status, the bytes, and
    /// its standard error.
    fn run(self, args: &[&str]) -> (i32, Vec<u8>, String) {
        let slave = self.slave.display().to_string();
        let args: Vec<String> = args.iter().map(|a| a.replace("{pty}", &slave)).collect();
        // Hold the terminal open so that reads wait for data rather than end early.
        let held = std::fs::OpenOptions::new()
            .read(true)
            .write(true)
            .open(&self.slave)
            .unwrap();
        let mut master = self.master;
        let reader = std::thread::spawn(move || {
            use std::io::Read;
            let mut bytes = Vec::new();
            let mut chunk = [0u8; 65536];
            // Ends with EIO once every terminal-side descriptor is closed.
            while let Ok(n) = master.read(&mut chunk) {
                if n == 0 {
                    break;
                }
                bytes.extend_from_slice(&chunk[..n]);
            }
            bytes
        });
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_beamplan"))
            .args(&args)
            .output()
            .unwrap();
        drop(held);
        let bytes = reader.join().unwrap();
        (
            out.status.code().unwrap(),
            bytes,
            String::from_utf8_lossy(&out.stderr).into_owned(),
        )
    }
}

/// An output on a character device is written into it in place: the bytes arrive (read
/// back through a pseudo-terminal), the node stays a device (never renamed over), no
/// temporary file is left beside it or in the temporary directory.
#[test]
fn an_output_on_a_character_device_is_written_in_place() {
    let dir = scratch("hostile-device-output");
    let special = SpecialFiles::new(&dir);
    // The path file, into a terminal: the same path as into a regular file.
    let regular = dir.join("regular.json");
    let ended = cli(&[
        "plan",
        "scenes/wall-gap.toml",
        "--json",
        regular.to_str().unwrap(),
    ]);
    assert_eq!(ended.code, 0, "{:?}", ended.message);
    let (code, bytes, err) = Pty::open().run(&["plan", "scenes/wall-gap.toml", "--json", "{pty}"]);
    assert_eq!(code, 0, "{err}");
    let in_place: serde_json::Value = serde_json::from_slice(&bytes).unwrap();
    let file: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&regular).unwrap()).unwrap();
    assert_eq!(in_place["waypoints"], file["waypoints"]);
    // A recording, staged in the temporary directory and copied into the terminal.
    let (code, bytes, err) = Pty::open().run(&["plan", "scenes/wall-gap.toml", "--rrd", "{pty}"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        bytes.starts_with(b"RRF2") && bytes.len() > 1000,
        "{} bytes",
        bytes.len()
    );
    // Every command's outputs onto device nodes (ours, and /dev/null itself).
    let null = special.null.to_str().unwrap();
    let link = special.link_null.to_str().unwrap();
    for args in [
        &[
            "plan",
            "scenes/wall-gap.toml",
            "--json",
            null,
            "--rrd",
            "/dev/null",
        ][..],
        &["plan", "scenes/wall-gap.toml", "--json", link],
        &["render", "scenes/wall-gap.toml", "--svg", null],
        &[
            "bench",
            "scenes/wall-gap.toml",
            "--runs",
            "1",
            "--planners",
            "rrt",
            "--csv",
            null,
            "--json",
            "/dev/null",
        ],
    ] {
        let ended = cli(args);
        assert_eq!(ended.code, 0, "{args:?}: {:?}", ended.message);
        special.intact().unwrap_or_else(|e| panic!("{args:?}: {e}"));
        assert_eq!(kind_of(Path::new("/dev/null")), "char");
    }
}

/// A full device (ENOSPC on every write) is an error, exit 2, for every output flag; and
/// a regular output of the same run is not replaced (devices are written first).
#[test]
fn a_full_device_reports_the_write_error() {
    let dir = scratch("hostile-full-device");
    let special = SpecialFiles::new(&dir);
    let out = Sentinels::new(dir.clone());
    let full = special.full.to_str().unwrap();
    let json = out.path("out.json");
    for args in [
        &["plan", "scenes/wall-gap.toml", "--json", full][..],
        &[
            "plan",
            "scenes/wall-gap.toml",
            "--rrd",
            full,
            "--json",
            &json,
        ],
        &["plan", "scenes/wall-gap.toml", "--json", "/dev/full"],
        &["render", "scenes/wall-gap.toml", "--svg", full],
        &[
            "bench",
            "scenes/wall-gap.toml",
            "--runs",
            "1",
            "--planners",
            "rrt",
            "--csv",
            full,
        ],
        &[
            "bench",
            "scenes/wall-gap.toml",
            "--runs",
            "1",
            "--planners",
            "rrt",
            "--json",
            full,
            "--csv",
            &out.path("out.csv"),
        ],
    ] {
        let ended = cli(args);
        let message = ended.message.unwrap_or_default();
        assert_eq!(ended.code, 2, "{args:?}: {message}");
        assert!(
            message.contains("a character device, written in place")
                && message.contains("No space left on device"),
            "{args:?}: {message}"
        );
        out.untouched().unwrap_or_else(|e| panic!("{args:?}: {e}"));
        special.intact().unwrap_or_else(|e| panic!("{args:?}: {e}"));
    }
}

/// A directory, a FIFO, a socket, a block device, a link to a FIFO and a dangling link
/// at an output path are refused before any work (the enclosed scene's run would take
/// its whole 1000 s limit), exit 2, with a message naming the flag, the path and what
/// it is; each stays as it was and nothing is created through the dangling link.
#[test]
fn a_non_regular_output_is_refused_before_any_work() {
    let dir = scratch("hostile-non-regular-output");
    let special = SpecialFiles::new(&dir);
    let enclosed = dir.join("enclosed.toml");
    std::fs::write(&enclosed, common::scenes::enclosed_goal_text()).unwrap();
    let enclosed = enclosed.to_str().unwrap();
    let mut cases: Vec<(&Path, String)> = vec![
        (&special.subdir, "it is a directory".into()),
        (&special.fifo, "it is a FIFO (named pipe)".into()),
        (&special.socket, "it is a socket".into()),
        (
            &special.link_fifo,
            format!(
                "it is a symbolic link to {}, which is a FIFO",
                special.fifo.display()
            ),
        ),
        (&special.dangling, "which does not exist".into()),
    ];
    if let Some(block) = &special.block {
        cases.push((block, "it is a block device".into()));
    }
    for (path, what) in &cases {
        let path = path.to_str().unwrap();
        for (flag, args) in [
            (
                "--json",
                vec!["plan", enclosed, "--time-limit", "1000", "--json", path],
            ),
            (
                "--rrd",
                vec!["plan", enclosed, "--time-limit", "1000", "--rrd", path],
            ),
            ("--svg", vec!["render", enclosed, "--svg", path]),
            (
                "--csv",
                vec!["bench", enclosed, "--time-limit", "1000", "--csv", path],
            ),
            (
                "--json",
                vec!["bench", enclosed, "--time-limit", "1000", "--json", path],
            ),
        ] {
            let (code, err) = beamplan_watched(&args);
            assert_eq!(code, 2, "{args:?}: {err}");
            assert!(
                err.contains(&format!("{flag} {path}: ")) && err.contains(what.as_str()),
                "{args:?}: {err}"
            );
            special.intact().unwrap_or_else(|e| panic!("{args:?}: {e}"));
        }
    }
    // The quick start's recording path too (its check of an earlier recording must not
    // open a FIFO).
    let quick = dir.join("quick");
    std::fs::create_dir(&quick).unwrap();
    mkfifo(&quick.join(beamplan::cli::QUICK_START_RECORDING));
    let (code, err) = common::command::beamplan_in(&quick, &[]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("it is a FIFO"), "{err}");
}

/// A symbolic link at an output path is followed: the file it points to is replaced (the
/// link kept), a device it points to is written in place; a dangling link is refused
/// (it is never replaced by a regular file, and nothing is created at its target).
#[test]
fn a_symlink_output_is_followed_and_a_dangling_one_refused() {
    let dir = scratch("hostile-symlink-output");
    let special = SpecialFiles::new(&dir);
    let link = special.link_file.to_str().unwrap();
    let ended = cli(&["plan", "scenes/wall-gap.toml", "--json", link]);
    assert_eq!(ended.code, 0, "{:?}", ended.message);
    assert_eq!(kind_of(&special.link_file), "symlink");
    let written: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&special.linked_file).unwrap()).unwrap();
    assert_eq!(written["solved"], true);
    assert!(temporaries_in(&special.dir).is_empty());
    let ended = cli(&[
        "plan",
        "scenes/wall-gap.toml",
        "--json",
        special.link_null.to_str().unwrap(),
    ]);
    assert_eq!(ended.code, 0, "{:?}", ended.message);
    let dangling = special.dangling.to_str().unwrap();
    let ended = cli(&["plan", "scenes/wall-gap.toml", "--rrd", dangling]);
    assert_eq!(ended.code, 2);
    assert!(
        ended
            .message
            .unwrap()
            .contains(&format!("--rrd {dangling}: it is a symbolic link to")),
    );
    special.intact().unwrap();
}

/// An output that names an input (the scene, render's path file), as the same path, a
/// symbolic link to it or a hard link, is refused before any work: exit 2, the input
/// unchanged.
#[test]
fn an_output_that_names_the_scene_is_refused() {
    let dir = scratch("hostile-input-as-output");
    let scene = dir.join("scene.toml");
    let text = std::fs::read_to_string("scenes/wall-gap.toml").unwrap();
    std::fs::write(&scene, &text).unwrap();
    let link = dir.join("link.toml");
    std::os::unix::fs::symlink(&scene, &link).unwrap();
    let hard = dir.join("hard.toml");
    std::fs::hard_link(&scene, &hard).unwrap();
    let path_file = dir.join("path.json");
    let s = scene.to_str().unwrap();
    let p = path_file.to_str().unwrap();
    assert_eq!(cli(&["plan", s, "--json", p]).code, 0);
    let path_text = std::fs::read_to_string(&path_file).unwrap();
    let relative = "./scene.toml";
    for spelling in [s, link.to_str().unwrap(), hard.to_str().unwrap()] {
        for args in [
            &["plan", s, "--json", spelling][..],
            &["plan", s, "--rrd", spelling],
            &["render", s, "--svg", spelling],
            &["bench", s, "--runs", "1", "--csv", spelling],
            &["bench", s, "--runs", "1", "--json", spelling],
            &[
                "bench",
                "scenes/wall-gap.toml",
                s,
                "--runs",
                "1",
                "--json",
                spelling,
            ],
        ] {
            let ended = cli(args);
            let message = ended.message.unwrap_or_default();
            assert_eq!(ended.code, 2, "{args:?}: {message}");
            assert!(
                message.contains(&format!("names the scene {s}")),
                "{args:?}: {message}"
            );
            assert_eq!(std::fs::read_to_string(&scene).unwrap(), text, "{args:?}");
        }
    }
    // Relative to the working directory, in a child process.
    let (code, err) =
        common::command::beamplan_in(&dir, &["plan", "scene.toml", "--json", relative]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("names the scene scene.toml"), "{err}");
    // render's path file.
    let ended = cli(&["render", s, "--path", p, "--svg", p]);
    assert_eq!(ended.code, 2);
    assert!(
        ended
            .message
            .unwrap()
            .contains(&format!("--svg {p} names the path file {p}"))
    );
    assert_eq!(std::fs::read_to_string(&path_file).unwrap(), path_text);
    assert_eq!(std::fs::read_to_string(&scene).unwrap(), text);
    assert!(temporaries_in(&dir).is_empty());
}

/// Two outputs of one command that name one file (the same path, another spelling of it,
/// a link to it) are refused before anything is written: the file is not created, or an
/// earlier one stays as it was.
#[test]
fn two_outputs_naming_one_file_are_refused_before_writing() {
    let dir = scratch("hostile-two-outputs");
    let x = dir.join("x");
    let xs = x.to_str().unwrap();
    let dotted = format!("{}/./x", dir.display());
    for (json, rrd) in [(xs, xs), (xs, dotted.as_str())] {
        let ended = cli(&["plan", "scenes/wall-gap.toml", "--json", json, "--rrd", rrd]);
        assert_eq!(ended.code, 2);
        assert!(
            ended
                .message
                .unwrap()
                .contains(&format!("--json {json} and --rrd {rrd} name the same file")),
        );
        assert_eq!(kind_of(&x), "absent", "{json} {rrd}");
    }
    std::fs::write(&x, "earlier").unwrap();
    let link = dir.join("link");
    std::os::unix::fs::symlink(&x, &link).unwrap();
    for args in [
        &["plan", "scenes/wall-gap.toml", "--json", xs, "--rrd", xs][..],
        &[
            "plan",
            "scenes/wall-gap.toml",
            "--json",
            link.to_str().unwrap(),
            "--rrd",
            xs,
        ],
        &[
            "bench",
            "scenes/wall-gap.toml",
            "--runs",
            "1",
            "--csv",
            xs,
            "--json",
            xs,
        ],
    ] {
        let ended = cli(args);
        let message = ended.message.unwrap_or_default();
        assert_eq!(ended.code, 2, "{args:?}: {message}");
        assert!(
            message.contains("name the same file"),
            "{args:?}: {message}"
        );
        assert_eq!(std::fs::read_to_string(&x).unwrap(), "earlier", "{args:?}");
    }
    assert!(temporaries_in(&dir).is_empty());
}

/// The temporary files a killed process (`kill -9`) left beside an output are removed by
/// the next run that writes that output; one a live process owns is kept, and so are
/// other outputs' and files that only look like ours.
#[test]
fn stale_temporaries_of_dead_processes_are_removed() {
    use std::process::Command;
    let dir = scratch("hostile-stale-temporaries");
    // A process that has ended (and been reaped): its PID is no live process's, unless
    // the system reuses it at once, which a PID allocator only does after wrapping around.
    let mut dead = Command::new("true").spawn().unwrap();
    dead.wait().unwrap();
    let dead = dead.id();
    let mut live = Command::new("sleep").arg("600").spawn().unwrap();
    let alive = live.id();
    let name = |target: &str, pid: u32| format!(".{target}.tmp-{pid}");
    let stale = [
        name("out.json", dead),
        name("out.rrd", dead),
        name("out.svg", dead),
    ];
    let kept = [
        name("out.json", alive),
        name("out.rrd", alive),
        name("other.json", dead),
        format!(".out.json.tmp-{dead}x"),
        ".out.json.tmp-".to_string(),
    ];
    for f in stale.iter().chain(&kept) {
        std::fs::write(dir.join(f), "left behind").unwrap();
    }
    let path = |f: &str| dir.join(f).display().to_string();
    let ended = cli(&[
        "plan",
        "scenes/wall-gap.toml",
        "--json",
        &path("out.json"),
        "--rrd",
        &path("out.rrd"),
    ]);
    assert_eq!(ended.code, 0, "{:?}", ended.message);
    let ended = cli(&["render", "scenes/wall-gap.toml", "--svg", &path("out.svg")]);
    assert_eq!(ended.code, 0, "{:?}", ended.message);
    let _ = live.kill();
    let _ = live.wait();
    let mut left = temporaries_in(&dir);
    left.sort();
    let mut expected: Vec<String> = kept.to_vec();
    expected.sort();
    assert_eq!(left, expected);
    // The function itself: nothing of a live process's, nor this process's own.
    let mine = dir.join(format!(".mine.tmp-{}", std::process::id()));
    std::fs::write(&mine, "mine").unwrap();
    assert_eq!(
        beamplan::output::staging::remove_stale_temporaries(&mine),
        0
    );
    assert!(mine.exists());
}

/// Numbers a user gave (or that follow from them) are echoed in messages in shortest
/// round-trip form, with an exponent when very large or very small: `1e308`, not 309
/// digits.
#[test]
fn numbers_in_messages_print_in_shortest_round_trip_form() {
    let dir = scratch("hostile-number-form");
    let write = |name: &str, from: &str, to: &str| {
        let text = std::fs::read_to_string("scenes/wall-gap.toml").unwrap();
        let path = dir.join(name);
        std::fs::write(&path, text.replacen(from, to, 1)).unwrap();
        path.display().to_string()
    };
    let radius = write("radius.toml", "radius = 0.01", "radius = -1e308");
    let resolution = write(
        "resolution.toml",
        "resolution = 0.01",
        "resolution = 1e-300",
    );
    for (args, needle) in [
        (
            vec!["plan", "scenes/wall-gap.toml", "--time-limit", "-1e308"],
            "--time-limit must be greater than 0, not -1e308",
        ),
        (
            vec!["plan", "scenes/wall-gap.toml", "--range", "1e-300"],
            "--range must be at least 0.01, not 1e-300",
        ),
        (
            vec!["shape", "--length", "1e308", "--delta", "0", "--phi", "0"],
            "--length 1e308 --delta 0 --phi 0 --model koh-liu",
        ),
        (
            vec![
                "ik",
                "--modules",
                "3",
                "--delta",
                "0.1",
                "--phi",
                "0.1",
                "--joint-limit",
                "1e300",
            ],
            "--joint-limit 1e300: give the largest joint angle",
        ),
        (
            vec!["ik", "--modules", "3", "--target", "1e300,0,0"],
            "ends at x = 1, not 1e300 (give X = 1, or --extensible)",
        ),
        (
            vec!["check", &radius],
            "`object.radius` -1e308 is beyond the accepted magnitude 1e9",
        ),
        (
            vec!["check", &resolution],
            "`planner.resolution` 1e-300 is outside the scene's resolution (1e-6 to 1 object length) range [1e-6, 1]",
        ),
    ] {
        let ended = cli(&args);
        let message = ended.message.unwrap_or_default();
        assert_eq!(ended.code, 2, "{args:?}: {message}");
        assert!(message.contains(needle), "{args:?}: {message}");
        assert!(!message.contains("0000000000"), "{args:?}: {message}");
    }
}

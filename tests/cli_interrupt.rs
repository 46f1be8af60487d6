//! Ctrl-C (SIGINT) or SIGTERM during `mobot run --record`: the run stops at the next tick with
//! exit status 130, the summary says it was interrupted, and the recording is a finished MCAP
//! file (footer and all) that `mobot replay --verify` re-simulates up to where it stopped.
//!
//! The child starts with SIGINT *ignored*, as a background job (CI) starts it: the binary's
//! handler must take over all the same.

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// The MCAP magic that starts and ends a finished file.
const MCAP_MAGIC: &[u8] = b"\x89MCAP0\r\n";

/// Bytes after which the run is surely under way: more than the first chunk (header, schemas,
/// channels, scene) and the default chunk of 256 kB, so the recorder has written messages.
const UNDER_WAY_BYTES: u64 = 300 * 1024;

fn mobot(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_mobot"))
        .args(args)
        .output()
        .expect("the mobot binary runs")
}

#[test]
fn ctrl_c_stops_the_run_with_130_and_leaves_a_finished_recording_that_verifies() {
    interrupt("INT");
}

#[test]
fn sigterm_stops_the_run_as_ctrl_c_does() {
    interrupt("TERM");
}

fn interrupt(signal: &str) {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("cli-interrupt-{signal}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("interrupted.mcap");
    let file_s = file.to_str().unwrap();

    // `trap '' INT` ignores SIGINT, and exec keeps it ignored: the CI case, on purpose.
    let mut child = Command::new("sh")
        .args(["-c", &format!("trap '' {signal}; exec \"$0\" \"$@\"")])
        .args([env!("CARGO_BIN_EXE_mobot"), "run", "couch-reorient"])
        .args(["--record", file_s])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("sh starts mobot");

    // Wait (a guard, not a measurement) until the recording has grown past its first chunk.
    let deadline = Instant::now() + Duration::from_secs(120);
    loop {
        let size = std::fs::metadata(&file).map(|m| m.len()).unwrap_or(0);
        if size > UNDER_WAY_BYTES {
            break;
        }
        if let Some(status) = child.try_wait().unwrap() {
            panic!("mobot ended ({status}) before it was interrupted");
        }
        if Instant::now() > deadline {
            let _ = child.kill();
            panic!("the recording did not grow past {UNDER_WAY_BYTES} bytes");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let pid = child.id().to_string();
    let kill = Command::new("kill")
        .args([&format!("-{signal}"), &pid])
        .status()
        .unwrap();
    assert!(kill.success(), "kill -{signal} {pid}");
    let out = child.wait_with_output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);

    assert_eq!(out.status.code(), Some(130), "{stdout}\n{stderr}");
    assert!(stdout.contains("stopped by Ctrl-C"), "{stdout}");
    assert!(stdout.contains("[interrupted]"), "{stdout}");
    assert!(stderr.contains(&format!("recorded {file_s}")), "{stderr}");

    // Finished: it ends with the footer's magic (not a file cut off mid-chunk).
    let bytes = std::fs::read(&file).unwrap();
    assert!(bytes.starts_with(MCAP_MAGIC));
    assert!(
        bytes.ends_with(MCAP_MAGIC),
        "the file ends without the MCAP footer"
    );
    let rec = mobot_sim::record::read_bytes(&bytes).expect("the recording reads back");
    assert!(rec.truncated.is_none(), "{:?}", rec.truncated);
    let end = rec.end_time_s();
    assert!(end > 1.0, "ran {end} s simulated before the interrupt");
    assert!(end < 900.0, "the run stopped before its timeout ({end} s)");

    let replay = mobot(&["replay", file_s]);
    assert_eq!(replay.status.code(), Some(0), "{replay:?}");
    let verify = mobot(&["replay", file_s, "--verify"]);
    let said = String::from_utf8_lossy(&verify.stdout);
    assert_eq!(verify.status.code(), Some(0), "{said}\n{verify:?}");
    assert!(said.contains("verified"), "{said}");
}

//! `cargo xtask serve` under load, as a separate process (the real binary,
//! serving a temporary directory with `--dir`): 3,000 slow clients, and a
//! file-descriptor limit of 64. Run with `--nocapture` to see the timings.
#![cfg(unix)]

use std::io::{BufRead, BufReader, ErrorKind, Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::path::PathBuf;
use std::process::{Child, Command, Stdio};
use std::sync::{Arc, Mutex};
use std::thread;
use std::time::{Duration, Instant};

/// The server's `HEAD_DEADLINE`.
const HEAD_DEADLINE: Duration = Duration::from_secs(5);
const SLOW_CLIENTS: usize = 3000;

/// The tests measure latencies: one at a time.
static SERIAL: Mutex<()> = Mutex::new(());

fn serial() -> std::sync::MutexGuard<'static, ()> {
    SERIAL.lock().unwrap_or_else(|e| e.into_inner())
}

fn temp_site(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("xtask-serve-it-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("index.html"), "<!doctype html><p>hi</p>\n").unwrap();
    let js: String = (0..200)
        .map(|i| format!("export const v{i} = {i};\n"))
        .collect();
    for name in ["a.js", "b.js", "c.js"] {
        std::fs::write(dir.join(name), &js).unwrap();
    }
    dir
}

/// The xtask binary serving `dir` on a free port; killed on drop.
struct Server {
    child: Child,
    addr: SocketAddr,
    stderr: Arc<Mutex<String>>,
    dir: PathBuf,
}

impl Server {
    /// `fd_limit`: run it under `ulimit -n`; `env`: extra environment.
    fn start(dir: PathBuf, fd_limit: Option<u32>, env: &[(&str, &str)]) -> Server {
        let exe = env!("CARGO_BIN_EXE_xtask");
        let mut cmd = match fd_limit {
            Some(n) => {
                let mut cmd = Command::new("sh");
                cmd.arg("-c")
                    .arg(format!(
                        "ulimit -n {n} && exec \"$0\" serve --dir \"$1\" --port 0"
                    ))
                    .arg(exe)
                    .arg(&dir);
                cmd
            }
            None => {
                let mut cmd = Command::new(exe);
                cmd.args(["serve", "--port", "0", "--dir"]).arg(&dir);
                cmd
            }
        };
        cmd.envs(env.iter().copied())
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped());
        let mut child = cmd.spawn().expect("start xtask serve");
        let stderr = Arc::new(Mutex::new(String::new()));
        let mut err_pipe = child.stderr.take().unwrap();
        let sink = Arc::clone(&stderr);
        thread::spawn(move || {
            let mut buf = [0u8; 4096];
            while let Ok(n) = err_pipe.read(&mut buf) {
                if n == 0 {
                    break;
                }
                sink.lock()
                    .unwrap()
                    .push_str(&String::from_utf8_lossy(&buf[..n]));
            }
        });
        let mut line = String::new();
        let mut out = BufReader::new(child.stdout.take().unwrap());
        out.read_line(&mut line).unwrap();
        let addr = line
            .trim()
            .strip_prefix("Serving http://")
            .and_then(|s| s.strip_suffix('/'))
            .unwrap_or_else(|| panic!("unexpected first line {line:?}: {}", stderr.lock().unwrap()))
            .parse()
            .unwrap();
        // Keep stdout open (and drained) for the server's lifetime.
        thread::spawn(move || std::io::copy(&mut out, &mut std::io::sink()));
        Server {
            child,
            addr,
            stderr,
            dir,
        }
    }

    fn assert_alive(&mut self) {
        assert!(
            self.child.try_wait().unwrap().is_none(),
            "the server exited; stderr:\n{}",
            self.stderr()
        );
        assert!(!self.stderr().contains("panicked"), "{}", self.stderr());
    }

    fn stderr(&self) -> String {
        self.stderr.lock().unwrap().clone()
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

/// A GET of `path`: (status line, body, time to the complete response).
fn timed_get(addr: SocketAddr, path: &str) -> (String, Vec<u8>, Duration) {
    let started = Instant::now();
    let mut s = TcpStream::connect(addr).unwrap();
    s.set_read_timeout(Some(Duration::from_secs(10))).unwrap();
    write!(
        s,
        "GET {path} HTTP/1.1\r\nHost: t\r\nAccept-Encoding: gzip\r\n\r\n"
    )
    .unwrap();
    let mut out = Vec::new();
    s.read_to_end(&mut out).unwrap();
    let elapsed = started.elapsed();
    let end = out
        .windows(4)
        .position(|w| w == b"\r\n\r\n")
        .unwrap_or_else(|| panic!("no complete head in {:?}", String::from_utf8_lossy(&out)))
        + 4;
    let body = out.split_off(end);
    let head = String::from_utf8(out).unwrap();
    (head.lines().next().unwrap().to_string(), body, elapsed)
}

/// Raises this process's soft fd limit to the hard one; returns it.
fn raise_own_fd_limit() -> libc::rlim_t {
    let mut lim = libc::rlimit {
        rlim_cur: 0,
        rlim_max: 0,
    };
    // SAFETY: getrlimit/setrlimit only read and write the struct passed in.
    unsafe {
        assert_eq!(libc::getrlimit(libc::RLIMIT_NOFILE, &mut lim), 0);
        if lim.rlim_cur < lim.rlim_max {
            lim.rlim_cur = lim.rlim_max;
            assert_eq!(libc::setrlimit(libc::RLIMIT_NOFILE, &lim), 0);
        }
    }
    lim.rlim_cur
}

/// Opens `n` connections that send a partial request head and stall.
fn open_slow(addr: SocketAddr, n: usize) -> Vec<(TcpStream, Instant)> {
    (0..n)
        .map(|i| {
            let mut s = TcpStream::connect(addr).unwrap();
            write!(s, "GET /slow{i} HTTP/1.1\r\nHost: slow\r\n").unwrap();
            (s, Instant::now())
        })
        .collect()
}

/// Whether the server has closed `s` (end of file, possibly after a 408).
fn closed_by_server(s: &mut TcpStream) -> bool {
    s.set_nonblocking(true).unwrap();
    let mut buf = [0u8; 1024];
    let closed = loop {
        match s.read(&mut buf) {
            Ok(0) => break true,
            Ok(_) => continue,
            Err(e) if e.kind() == ErrorKind::WouldBlock => break false,
            Err(_) => break true,
        }
    };
    s.set_nonblocking(false).unwrap();
    closed
}

/// 3,000 connections that send part of a head and stall (and 5 that trickle
/// a byte every 200 ms) do not delay a normal GET; the head deadline then
/// closes every one of them (with a 408) at 5 s, not before; the server is
/// still up afterwards.
#[test]
fn slow_clients_do_not_starve_a_normal_get() {
    let _serial = serial();
    let test_started = Instant::now();
    let limit = raise_own_fd_limit();
    assert!(
        limit >= SLOW_CLIENTS as libc::rlim_t + 100,
        "the hard RLIMIT_NOFILE ({limit}) is too low for {SLOW_CLIENTS} connections"
    );
    let mut server = Server::start(temp_site("slow"), None, &[]);
    let addr = server.addr;
    let (status, _, _) = timed_get(addr, "/");
    assert_eq!(status, "HTTP/1.1 200 OK");

    // Tricklers: a byte every 200 ms; each records when the server closed it.
    let tricklers = thread::spawn(move || {
        let mut conns: Vec<(TcpStream, Instant, Option<Duration>)> = (0..5)
            .map(|_| (TcpStream::connect(addr).unwrap(), Instant::now(), None))
            .collect();
        let give_up = Instant::now() + HEAD_DEADLINE * 3;
        while conns.iter().any(|c| c.2.is_none()) && Instant::now() < give_up {
            for (s, opened, closed) in conns.iter_mut().filter(|c| c.2.is_none()) {
                if closed_by_server(s) || s.write_all(b"X").is_err() {
                    *closed = Some(opened.elapsed());
                }
            }
            thread::sleep(Duration::from_millis(200));
        }
        conns.into_iter().map(|c| c.2).collect::<Vec<_>>()
    });

    let t = Instant::now();
    let mut slow = open_slow(addr, SLOW_CLIENTS);
    let open_time = t.elapsed();

    // Normal GETs while all of them are held open.
    let mut worst = Duration::ZERO;
    for path in ["/", "/a.js", "/b.js", "/index.html", "/c.js"] {
        let (status, body, elapsed) = timed_get(addr, path);
        assert_eq!(status, "HTTP/1.1 200 OK", "{path}");
        assert!(!body.is_empty());
        worst = worst.max(elapsed);
    }
    assert!(
        worst < Duration::from_secs(1),
        "a normal GET took {worst:?} under {SLOW_CLIENTS} slow connections"
    );
    // None of them was closed to make room (and the deadline is not up).
    let first_age = slow[0].1.elapsed();
    if first_age < HEAD_DEADLINE - Duration::from_millis(500) {
        assert!(!closed_by_server(&mut slow[0].0), "closed early");
        assert!(!closed_by_server(&mut slow[SLOW_CLIENTS - 1].0));
    }

    // The head deadline closes every slow connection, with a 408.
    let mut answered_408 = 0;
    let mut earliest = Duration::MAX;
    let mut latest = Duration::ZERO;
    for (s, opened) in &mut slow {
        let limit = *opened + HEAD_DEADLINE + Duration::from_secs(3);
        let left = limit.saturating_duration_since(Instant::now());
        s.set_read_timeout(Some(left.max(Duration::from_millis(1))))
            .unwrap();
        let mut out = Vec::new();
        match s.read_to_end(&mut out) {
            Ok(_) => {}
            Err(e) if e.kind() == ErrorKind::WouldBlock || e.kind() == ErrorKind::TimedOut => {
                panic!(
                    "a slow connection is still open {:?} after it opened",
                    opened.elapsed()
                )
            }
            Err(_) => {} // reset: closed too
        }
        let age = opened.elapsed();
        earliest = earliest.min(age);
        latest = latest.max(age);
        if out.starts_with(b"HTTP/1.1 408 ") {
            answered_408 += 1;
        }
    }
    let deadline_closed_at = test_started.elapsed();
    drop(slow);
    let trickled = tricklers.join().unwrap();
    for closed in &trickled {
        let closed = closed.expect("a trickling connection was never closed");
        assert!(
            closed >= HEAD_DEADLINE - Duration::from_millis(300)
                && closed < HEAD_DEADLINE + Duration::from_secs(2),
            "a trickling connection closed after {closed:?}"
        );
    }

    let (status, _, after) = timed_get(addr, "/a.js");
    assert_eq!(status, "HTTP/1.1 200 OK");
    server.assert_alive();
    eprintln!(
        "{SLOW_CLIENTS} slow connections opened in {open_time:?}; worst normal GET {worst:?}; \
         {answered_408} answered 408, closed {earliest:?}..{latest:?} after opening \
         (all closed {deadline_closed_at:?} into the test); tricklers closed at {trickled:?}; \
         GET afterwards {after:?}; whole test {:?}",
        test_started.elapsed()
    );
    // Nearly all get the 408; a few may see only the close under load.
    assert!(answered_408 >= SLOW_CLIENTS * 9 / 10, "{answered_408}");
    assert!(
        earliest >= HEAD_DEADLINE - Duration::from_millis(500),
        "{earliest:?}"
    );
}

/// Under `ulimit -n 64`, 300 stalled connections exhaust the server's
/// descriptors. `connection_cap`: with its own bound (48 here) the server sheds
/// the oldest slow connections; with the bound lifted it runs into `EMFILE`
/// in `accept()` (and in reading a file) and sheds then. Either way a
/// normal GET of a file never read before is answered within a second, the
/// server stays up, and serves again once the connections are gone.
fn survives_fd_exhaustion(tag: &str, env: &[(&str, &str)], expect_emfile: bool) {
    let _serial = serial();
    raise_own_fd_limit();
    let mut server = Server::start(temp_site(tag), Some(64), env);
    let addr = server.addr;
    let (status, _, _) = timed_get(addr, "/");
    assert_eq!(status, "HTTP/1.1 200 OK");

    let t = Instant::now();
    let mut slow = open_slow(addr, 300);
    let open_time = t.elapsed();
    let (status, body, elapsed) = timed_get(addr, "/a.js");
    assert_eq!(status, "HTTP/1.1 200 OK", "stderr:\n{}", server.stderr());
    assert!(!body.is_empty());
    assert!(elapsed < Duration::from_secs(1), "{elapsed:?}");
    server.assert_alive();
    thread::sleep(Duration::from_millis(100));
    let shed = slow
        .iter_mut()
        .filter_map(|(s, _)| closed_by_server(s).then_some(()))
        .count();
    // The newest ones fit; the others were shed to make room.
    assert!(shed >= 300 - 64, "only {shed} of 300 shed");

    drop(slow);
    thread::sleep(Duration::from_millis(100));
    let (status, _, again) = timed_get(addr, "/b.js");
    assert_eq!(status, "HTTP/1.1 200 OK");
    server.assert_alive();
    let stderr = server.stderr();
    assert_eq!(
        stderr.contains("Too many open files"),
        expect_emfile,
        "stderr:\n{stderr}"
    );
    eprintln!(
        "{tag}: 300 slow connections opened in {open_time:?}, {shed} shed; GET {elapsed:?}, \
         then {again:?}; stderr: {:?}",
        stderr.lines().collect::<Vec<_>>()
    );
}

#[test]
fn fd_exhaustion_within_the_connection_bound() {
    survives_fd_exhaustion("fd-bound", &[], false);
}

#[test]
fn fd_exhaustion_emfile_in_accept() {
    survives_fd_exhaustion(
        "fd-emfile",
        &[("XTASK_SERVE_MAX_CONNECTIONS", "100000")],
        true,
    );
}

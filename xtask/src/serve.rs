//! `cargo xtask serve`: a tiny static file server (std only, one thread per
//! connection, `Connection: close` on every response).

use std::io::{self, Read, Write};
use std::net::{SocketAddr, TcpListener, TcpStream};
use std::path::{Component, Path, PathBuf};
use std::thread;
use std::time::Duration;

use crate::dist;
use crate::util::Result;

const DEFAULT_PORT: u16 = 8000;
const MAX_REQUEST_HEAD: usize = 16 * 1024;
const IO_TIMEOUT: Duration = Duration::from_secs(10);

/// Parses `serve` arguments, builds `dist/` unless `--no-build`, then serves
/// it until the process is killed.
pub fn cli(args: &[String]) -> Result<()> {
    let mut port = DEFAULT_PORT;
    let mut build = true;
    let mut args = args.iter();
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--no-build" => build = false,
            "--port" => {
                let value = args.next().ok_or("--port needs a value")?;
                port = parse_port(value)?;
            }
            other => match other.strip_prefix("--port=") {
                Some(value) => port = parse_port(value)?,
                None => return Err(format!("unexpected argument `{other}`").into()),
            },
        }
    }
    if build {
        dist::dist()?;
    }
    let root = dist::dist_dir();
    if !root.is_dir() {
        return Err(format!("{} does not exist; run `cargo xtask dist`", root.display()).into());
    }
    let (addr, handle) = spawn(root, port)?;
    println!("Serving http://{addr}/");
    handle
        .join()
        .map_err(|_| "server thread panicked".into())
        .and_then(|r| r.map_err(Into::into))
}

fn parse_port(value: &str) -> Result<u16> {
    value
        .parse()
        .map_err(|_| format!("invalid port `{value}`").into())
}

/// Binds `127.0.0.1:port` (0 picks a free port) and serves `root` from a
/// background thread. Returns the bound address and the accept-loop handle.
pub fn spawn(
    root: PathBuf,
    port: u16,
) -> io::Result<(SocketAddr, thread::JoinHandle<io::Result<()>>)> {
    let listener = TcpListener::bind(("127.0.0.1", port))?;
    let addr = listener.local_addr()?;
    let root = root.canonicalize()?;
    let handle = thread::spawn(move || {
        for stream in listener.incoming() {
            let stream = match stream {
                Ok(s) => s,
                Err(err) => {
                    eprintln!("serve: accept failed: {err}");
                    continue;
                }
            };
            let root = root.clone();
            thread::spawn(move || {
                if let Err(err) = handle_connection(stream, &root) {
                    eprintln!("serve: {err}");
                }
            });
        }
        Ok(())
    });
    Ok((addr, handle))
}

fn handle_connection(mut stream: TcpStream, root: &Path) -> io::Result<()> {
    stream.set_read_timeout(Some(IO_TIMEOUT))?;
    stream.set_write_timeout(Some(IO_TIMEOUT))?;
    let head = match read_head(&mut stream)? {
        Some(head) => head,
        None => return Ok(()), // client went away without a request
    };
    let request_line = head.lines().next().unwrap_or("");
    let mut parts = request_line.split_whitespace();
    let (method, target) = match (parts.next(), parts.next(), parts.next()) {
        (Some(m), Some(t), Some(v)) if v.starts_with("HTTP/") => (m, t),
        _ => return respond_error(&mut stream, 400, true),
    };
    let with_body = method != "HEAD";
    if method != "GET" && method != "HEAD" {
        return respond_error(&mut stream, 405, with_body);
    }
    match resolve(root, target) {
        Ok(path) => match std::fs::read(&path) {
            Ok(body) => respond(&mut stream, 200, content_type(&path), &body, with_body),
            Err(_) => respond_error(&mut stream, 404, with_body),
        },
        Err(status) => respond_error(&mut stream, status, with_body),
    }
}

/// Reads the request line and headers (everything up to the blank line).
fn read_head(stream: &mut TcpStream) -> io::Result<Option<String>> {
    let mut buf = Vec::new();
    let mut chunk = [0u8; 2048];
    while !buf.windows(4).any(|w| w == b"\r\n\r\n") {
        if buf.len() > MAX_REQUEST_HEAD {
            break;
        }
        let n = stream.read(&mut chunk)?;
        if n == 0 {
            if buf.is_empty() {
                return Ok(None);
            }
            break;
        }
        buf.extend_from_slice(&chunk[..n]);
    }
    Ok(Some(String::from_utf8_lossy(&buf).into_owned()))
}

/// Maps a request target to a file below `root`, or an HTTP error status.
/// The query string and fragment are ignored, so `/?a=1` serves
/// `index.html`; directories serve their `index.html`; any `..` segment is
/// rejected with 403.
fn resolve(root: &Path, target: &str) -> std::result::Result<PathBuf, u16> {
    let path = target.split(['?', '#']).next().unwrap_or("");
    if !path.starts_with('/') {
        return Err(400);
    }
    let decoded = percent_decode(path).ok_or(400u16)?;
    if decoded.contains('\0') || decoded.contains('\\') {
        return Err(400);
    }
    let mut file = root.to_path_buf();
    for segment in decoded.split('/') {
        match segment {
            "" | "." => {}
            ".." => return Err(403),
            s => {
                // A segment must be a single plain name (no root, no prefix).
                let mut comps = Path::new(s).components();
                match (comps.next(), comps.next()) {
                    (Some(Component::Normal(_)), None) => file.push(s),
                    _ => return Err(403),
                }
            }
        }
    }
    if file.is_dir() {
        file.push("index.html");
    } else if decoded.ends_with('/') {
        // `/index.html/`: a file is not a folder (its relative assets would break).
        return Err(404);
    }
    if !file.is_file() {
        return Err(404);
    }
    // Symlinks must not lead outside the served directory either.
    match file.canonicalize() {
        Ok(real) if real.starts_with(root) => Ok(real),
        _ => Err(403),
    }
}

/// Decodes `%XX` escapes; `None` for malformed escapes or non-UTF-8 results.
fn percent_decode(s: &str) -> Option<String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = s.get(i + 1..i + 3)?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// MIME type by file extension.
fn content_type(path: &Path) -> &'static str {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    match ext.as_deref() {
        Some("html" | "htm") => "text/html; charset=utf-8",
        Some("js" | "mjs") => "text/javascript; charset=utf-8",
        Some("css") => "text/css; charset=utf-8",
        Some("wasm") => "application/wasm",
        Some("png") => "image/png",
        Some("svg") => "image/svg+xml",
        Some("csv") => "text/csv; charset=utf-8",
        Some("json" | "map") => "application/json",
        Some("txt") => "text/plain; charset=utf-8",
        Some("ico") => "image/x-icon",
        Some("jpg" | "jpeg") => "image/jpeg",
        Some("woff2") => "font/woff2",
        _ => "application/octet-stream",
    }
}

fn reason(status: u16) -> &'static str {
    match status {
        200 => "OK",
        400 => "Bad Request",
        403 => "Forbidden",
        404 => "Not Found",
        405 => "Method Not Allowed",
        _ => "Error",
    }
}

fn respond(
    stream: &mut TcpStream,
    status: u16,
    content_type: &str,
    body: &[u8],
    with_body: bool,
) -> io::Result<()> {
    let mut head = format!(
        "HTTP/1.1 {status} {}\r\nContent-Type: {content_type}\r\nContent-Length: {}\r\n\
         Cache-Control: no-store\r\nX-Content-Type-Options: nosniff\r\n\
         Access-Control-Allow-Origin: *\r\nConnection: close\r\n",
        reason(status),
        body.len()
    );
    if status == 405 {
        head.push_str("Allow: GET, HEAD\r\n");
    }
    head.push_str("\r\n");
    stream.write_all(head.as_bytes())?;
    if with_body {
        stream.write_all(body)?;
    }
    stream.flush()
}

fn respond_error(stream: &mut TcpStream, status: u16, with_body: bool) -> io::Result<()> {
    let body = format!("{status} {}\n", reason(status));
    respond(
        stream,
        status,
        "text/plain; charset=utf-8",
        body.as_bytes(),
        with_body,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::fs;

    fn temp_site(tag: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("xtask-serve-{tag}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(dir.join("pkg")).unwrap();
        fs::write(dir.join("index.html"), "<!doctype html><p>hi</p>").unwrap();
        fs::write(dir.join("pkg/app.wasm"), b"\0asm\x01\0\0\0").unwrap();
        fs::write(dir.join("app.js"), "export {};").unwrap();
        dir.canonicalize().unwrap()
    }

    fn get(addr: SocketAddr, request: &str) -> String {
        let mut s = TcpStream::connect(addr).unwrap();
        s.write_all(request.as_bytes()).unwrap();
        let mut out = Vec::new();
        // The server closes the connection, so read_to_end terminates even
        // though the request asked for keep-alive.
        s.read_to_end(&mut out).unwrap();
        String::from_utf8_lossy(&out).into_owned()
    }

    #[test]
    fn mime_types() {
        assert_eq!(content_type(Path::new("a.wasm")), "application/wasm");
        assert!(content_type(Path::new("a.mjs")).starts_with("text/javascript"));
        assert!(content_type(Path::new("a.JS")).starts_with("text/javascript"));
        assert!(content_type(Path::new("a.css")).starts_with("text/css"));
        assert!(content_type(Path::new("a.csv")).starts_with("text/csv"));
        assert_eq!(content_type(Path::new("a.svg")), "image/svg+xml");
        assert_eq!(content_type(Path::new("a.png")), "image/png");
        assert_eq!(content_type(Path::new("a")), "application/octet-stream");
    }

    #[test]
    fn percent_decoding() {
        assert_eq!(percent_decode("/a%20b").as_deref(), Some("/a b"));
        assert_eq!(percent_decode("/%2e%2e/x").as_deref(), Some("/../x"));
        assert_eq!(percent_decode("/bad%2"), None);
        assert_eq!(percent_decode("/bad%zz"), None);
    }

    #[test]
    fn resolves_paths() {
        let root = temp_site("resolve");
        assert_eq!(resolve(&root, "/"), Ok(root.join("index.html")));
        assert_eq!(resolve(&root, "/?angle=45"), Ok(root.join("index.html")));
        assert_eq!(resolve(&root, "/app.js?v=2"), Ok(root.join("app.js")));
        assert_eq!(resolve(&root, "/pkg/"), Err(404));
        assert_eq!(
            resolve(&root, "/pkg/app.wasm"),
            Ok(root.join("pkg/app.wasm"))
        );
        assert_eq!(resolve(&root, "/nope.js"), Err(404));
        assert_eq!(resolve(&root, "/index.html/"), Err(404));
        assert_eq!(resolve(&root, "/../etc/passwd"), Err(403));
        assert_eq!(resolve(&root, "/pkg/%2e%2e/%2e%2e/etc/passwd"), Err(403));
        assert_eq!(resolve(&root, "/a%5c..%5cb"), Err(400));
        assert_eq!(resolve(&root, "relative"), Err(400));
        fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn serves_over_tcp() {
        let root = temp_site("tcp");
        let (addr, _handle) = spawn(root.clone(), 0).unwrap();

        let ok = get(
            addr,
            "GET /pkg/app.wasm HTTP/1.1\r\nHost: x\r\nConnection: keep-alive\r\n\r\n",
        );
        assert!(ok.starts_with("HTTP/1.1 200 OK\r\n"), "{ok}");
        assert!(ok.contains("Content-Type: application/wasm\r\n"));
        // Sandboxed iframes (opaque origin) load the modules and the wasm as
        // cross-origin requests; and no MIME sniffing.
        assert!(ok.contains("Access-Control-Allow-Origin: *\r\n"));
        assert!(ok.contains("X-Content-Type-Options: nosniff\r\n"));
        assert!(ok.contains("Content-Length: 8\r\n"));
        assert!(ok.contains("Connection: close\r\n"));

        let head = get(addr, "HEAD / HTTP/1.1\r\nHost: x\r\n\r\n");
        assert!(head.contains("Content-Type: text/html"));
        assert!(head.ends_with("\r\n\r\n"), "HEAD must not send a body");

        let missing = get(addr, "GET /missing.css HTTP/1.1\r\n\r\n");
        assert!(missing.starts_with("HTTP/1.1 404 Not Found"));
        let traversal = get(addr, "GET /../Cargo.toml HTTP/1.1\r\n\r\n");
        assert!(traversal.starts_with("HTTP/1.1 403 Forbidden"));
        let post = get(addr, "POST / HTTP/1.1\r\nContent-Length: 0\r\n\r\n");
        assert!(post.starts_with("HTTP/1.1 405"));

        fs::remove_dir_all(&root).unwrap();
    }
}

//! On wasm32, the C math functions that `f64`'s methods call for `sin`, `cos`, `tan`,
//! `atan`, `atan2`, `ln` and `powf` are the browser's `Math` functions, not
//! compiler-builtins' port of musl's libm.
//!
//! Why: libm was 14,183 B of the wasm before `wasm-opt` (`twiggy top` of the
//! `--keep-debug` build), 8,509 B of it sin, cos and tan with their argument reduction
//! (`rem_pio2_large` alone 3,979 B) and 2,179 B `pow`. With these from the browser
//! the wasm is 114,244 -> 109,469 B gzipped and the page 153,167 -> 148,546 B (`cargo
//! xtask dist`; docs/performance.md). A call of the browser's function costs more than
//! libm's in the wasm (V8 calls it as an import: no inlining), so the hot ones stay
//! libm's: `tanh`, `cosh`, `sinh`, `exp`, `expm1`, `log1p` and `hypot` (the quadrature,
//! the sweep and `asinh`: 64,000 of the 90,000 calls of one `solve()`). With those from
//! the browser too the wasm was 108,163 B, but a V0 step took 22 % longer and `solve()`
//! 65 %; with these, the steps are as fast (within the noise) and `solve()` takes
//! about 0.3 ms (20 %) longer.
//!
//! How: the compiler-builtins symbols are weak on wasm32, so a `#[no_mangle]` function
//! of the same C name here is the one the linker keeps, for every caller: this crate's
//! `f64::sin` as well as plotters' and num-complex's. Each is one call of the import of
//! `Math.NAME` (js-sys). `cargo xtask dist` removes their wasm exports (rustc exports
//! every `#[no_mangle]` function of a cdylib) so that `wasm-opt` inlines them, and binds
//! the imports to `Math.NAME` itself rather than to a JS wrapper (xtask/src/dist.rs,
//! `BROWSER_MATH`, the list below: a test there compares the two).
//!
//! Natively nothing changes: std's methods call the platform's libm, so `cargo test`,
//! the figures and `examples/solve` are as before. The browser's functions are
//! fdlibm's algorithms, as libm's are; the e2e tests compare the page's `solve()` with
//! the native one.
#![cfg(target_arch = "wasm32")]

use js_sys::Math;

/// `name(args) -> Math.name(args)`, with the C symbol `name`.
macro_rules! browser_math {
    ($($name:ident($($arg:ident),+);)+) => {
        $(
            #[no_mangle]
            pub extern "C" fn $name($($arg: f64),+) -> f64 {
                Math::$name($($arg),+)
            }
        )+
    };
}

browser_math! {
    sin(x);
    cos(x);
    tan(x);
    atan(x);
    atan2(y, x);
    log(x);
    pow(x, y);
}

//! `cargo run --release --example figures -- OUT_DIR` (or `cargo xtask figures`):
//! the paper's Figures 2-7 with the paper's parameters, as SVG files. Figures
//! 2, 3, 4 (right), 5, 6 and 7 are drawn as the paper draws them by
//! `chart::figures`; Figure 4 (left) and the three single-ball panels of
//! Figure 5 are the page's own charts. docs/figures/README.md lists each file.

// SVG output needs plotters' svg_backend, a native-only dev-dependency
// feature; on wasm32 this example is an empty program.
#[cfg(not(target_arch = "wasm32"))]
mod native {
    use plotters::prelude::*;
    use projectile_widget::chart::figures;
    use projectile_widget::chart::scene::{Overlays, Scene};
    use projectile_widget::chart::text::Text;
    use projectile_widget::chart::{ChartKind, Input, Style};
    use projectile_widget::physics::sweep::Sweep;
    use projectile_widget::physics::{Launch, Models};
    use std::path::{Path, PathBuf};
    use std::process::ExitCode;

    const SIZE: (u32, u32) = (720, 520);

    type Drawn = Result<(), String>;

    /// Where the figures go, and how they are drawn.
    struct Out<'a> {
        dir: &'a Path,
        style: Style,
        text: Text,
    }

    fn svg(out: &Out, name: &str, kind: ChartKind, scene: &Scene, sweep: Option<&Sweep>) -> Drawn {
        let path = out.dir.join(format!("{name}.svg"));
        let root = SVGBackend::new(&path, SIZE).into_drawing_area();
        let input = Input {
            scene,
            sweep,
            optimum: None,
            kept: &[],
            probe: None,
            style: &out.style,
            text: &out.text,
            view: None,
        };
        kind.draw(&root, &input).map_err(|e| e.to_string())?;
        println!("wrote {}", path.display());
        Ok(())
    }

    fn launch(v0: f64, theta0: f64, k: f64) -> Result<Launch, String> {
        Launch::new(v0, theta0, k, 9.81).map_err(|e| e.to_string())
    }

    fn run(dir: &Path) -> Drawn {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        let text = Text::english();
        if !text.missing().is_empty() {
            return Err(format!("the English catalog lacks {:?}", text.missing()));
        }
        let out = Out {
            dir,
            style: Style::default(),
            text,
        };

        // Figures 2, 3, 4 (right), 5, 6, 7 as the paper draws them.
        for fig in figures::all(&out.text).map_err(|e| e.to_string())? {
            let path = out.dir.join(format!("{}.svg", fig.name));
            let root = SVGBackend::new(&path, fig.size).into_drawing_area();
            figures::draw(&root, &fig, &out.style, &out.text).map_err(|e| e.to_string())?;
            println!("wrote {}", path.display());
        }

        // Figure 4 (left): x(theta), V0 = 120 m/s, theta0 = 45 deg: the page's chart.
        let m = Models::new(&launch(120.0, 45.0, 0.000625)?);
        let scene = Scene::new(&m, Overlays::default());
        svg(&out, "fig4-x-of-theta", ChartKind::Angle, &scene, None)?;

        // Figure 5, one ball a panel: the page's sweep chart (quadrature,
        // (11), (12), (13)) at Figure 5's launches, each on its own axis.
        for (name, v0, k) in [
            ("fig5-baseball", 120.0, 0.000625),
            ("fig5-tennis", 70.0, 0.002),
            ("fig5-shuttlecock", 100.0, 0.022),
        ] {
            let l = launch(v0, 45.0, k)?;
            let m = Models::new(&l);
            let scene = Scene::new(&m, Overlays::default());
            let s = Sweep::widget(&l);
            svg(&out, name, ChartKind::Sweep, &scene, Some(&s))?;
        }
        Ok(())
    }

    pub fn main() -> ExitCode {
        let dir: PathBuf = std::env::args()
            .nth(1)
            .unwrap_or_else(|| "docs/figures".into())
            .into();
        match run(&dir) {
            Ok(()) => ExitCode::SUCCESS,
            Err(msg) => {
                eprintln!("error: {msg}");
                ExitCode::FAILURE
            }
        }
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    native::main()
}

#[cfg(target_arch = "wasm32")]
fn main() {}

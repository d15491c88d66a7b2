//! An arm you can read (issue 19): the arm pane fitted to the keypad, the
//! arm and its trail, filling a good share of the pane; key labels where a
//! click on them lands; ghost arms numbered as their table rows; every shape
//! told apart without colour.

use crate::common;

use alvis_tui::app::{AlvisView, App, Command, Pane, Pointer, TRAIL, Trail};
use alvis_tui::sim::model::agent::forces::Forces;
use alvis_tui::sim::model::run::{Run, body};
use alvis_tui::ui::{canvases, render, render_to_string, spot_at};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier};

const SIZES: [(u16, u16); 3] = [(80, 24), (120, 40), (200, 60)];

/// The paper run grown up (120 goals), then stepped to an iteration where
/// the do-be pulls and a don't-be pushes, with the tip's trail.
fn grown() -> (Run, Vec<(f64, f64)>) {
    let mut run = common::run("paper");
    run.run_goals(120);
    let mut trail = Trail::default();
    loop {
        run.step();
        trail.push(run.tip());
        let t = run.goal as usize;
        let f = Forces::of(&run.alvis, &run.preset.alvis, &body(&run.preset, &run.net), &run.arm, t);
        let strong = |v: &alvis_tui::sim::model::body::robot::Config| v.norm() > 0.05;
        if run.iterations_this_goal > TRAIL as u64 && strong(&f.pull) && strong(&f.push) {
            return (run, trail.points());
        }
    }
}

fn app_of((run, trail): &(Run, Vec<(f64, f64)>), color: bool) -> App {
    let mut app = App::new(color);
    app.view = Some(AlvisView::still(run, trail.clone()));
    app
}

fn buffer(app: &App, (w, h): (u16, u16)) -> Buffer {
    let mut terminal = Terminal::new(TestBackend::new(w, h)).unwrap();
    terminal.draw(|f| render(f, app)).unwrap();
    terminal.backend().buffer().clone()
}

fn arm_canvas(app: &App, (w, h): (u16, u16)) -> Rect {
    let (_, rect, _) = canvases(Rect::new(0, 0, w, h), app)
        .into_iter()
        .find(|(pane, _, _)| *pane == Pane::Arm)
        .expect("an arm pane");
    rect
}

fn cells(rect: Rect) -> impl Iterator<Item = (u16, u16)> {
    (rect.top()..rect.bottom()).flat_map(move |y| (rect.left()..rect.right()).map(move |x| (x, y)))
}

/// The arm pane's cells as text, one line per row.
fn pane_text(buf: &Buffer, rect: Rect) -> String {
    (rect.top()..rect.bottom())
        .map(|y| {
            (rect.left()..rect.right())
                .map(|x| buf[(x, y)].symbol())
                .collect::<String>()
                + "\n"
        })
        .collect()
}

#[test]
fn the_arm_keys_and_trail_fill_a_quarter_of_the_arm_pane() {
    let run = grown();
    let app = app_of(&run, true);
    for size in [(80, 24), (120, 40)] {
        let buf = buffer(&app, size);
        let rect = arm_canvas(&app, size);
        let inked = cells(rect).filter(|&c| buf[c].symbol() != " ").count();
        let share = inked as f64 / f64::from(rect.area());
        assert!(
            share >= 0.25,
            "{size:?}: {inked} of {} cells inked ({share:.3})\n{}",
            rect.area(),
            pane_text(&buf, rect)
        );
    }
}

#[test]
fn a_click_on_each_key_label_poses_that_keys_goal() {
    let run = grown();
    for size in SIZES {
        let mut app = app_of(&run, true);
        let buf = buffer(&app, size);
        let rect = arm_canvas(&app, size);
        let labels = app.view.as_ref().unwrap().goals.labels.clone();
        let screen = Rect::new(0, 0, size.0, size.1);
        for (g, label) in labels.iter().enumerate() {
            let at: Vec<(u16, u16)> = cells(rect).filter(|&c| buf[c].symbol() == label).collect();
            assert_eq!(at.len(), 1, "{size:?}: label {label} once\n{}", pane_text(&buf, rect));
            let spot = spot_at(screen, &app, at[0].0, at[0].1);
            assert_eq!(spot.and_then(|s| s.key), Some(g), "{size:?}: label {label}");
            assert_eq!(
                app.on_pointer(Pointer::Press, spot),
                Some(Command::PoseGoal(g as u32)),
                "{size:?}: a click on {label}"
            );
        }
        let anchor = cells(rect).filter(|&c| buf[c].symbol() == "◆").count();
        assert_eq!(anchor, 1, "{size:?}: the anchor is never overwritten");
    }
}

#[test]
fn the_fitted_arm_and_its_arrows() {
    let run = grown();
    let app = app_of(&run, false);
    for (w, h) in SIZES {
        let screen = render_to_string(&app, w, h);
        assert!(
            screen.contains("anchor") && screen.contains("━▶") && screen.contains("┄»"),
            "{screen}"
        );
        insta::assert_snapshot!(format!("grown_{w}x{h}"), screen);
    }
}

#[test]
fn each_ghost_carries_its_number_in_its_rows_style() {
    let run = grown();
    let app = app_of(&run, true);
    let alvis = app.view.as_ref().unwrap().alvis().unwrap().clone();
    assert_eq!(alvis.dont_bes.len(), 4);
    for size in SIZES {
        let buf = buffer(&app, size);
        let (_, canvas, _) = canvases(Rect::new(0, 0, size.0, size.1), &app)
            .into_iter()
            .find(|(pane, _, _)| *pane == Pane::DontBe)
            .unwrap();
        let text = pane_text(&buf, canvas);
        let mut fgs = std::collections::BTreeSet::new();
        for i in 0..4 {
            let number = if i == alvis.winner {
                format!("[{}]", i + 1)
            } else {
                format!("{}", i + 1)
            };
            assert_eq!(
                text.matches(&number).count(),
                1,
                "{size:?}: ghost {number} once\n{text}"
            );
            // The ghost's number and its row's number share a style.
            let digit = (i + 1).to_string();
            let ghost = cells(canvas)
                .find(|&c| buf[c].symbol() == digit)
                .map(|c| (buf[c].fg, buf[c].modifier));
            let row_cells = Rect::new(canvas.x, canvas.bottom() + 1 + i as u16, 4, 1);
            let row = cells(row_cells)
                .find(|&c| buf[c].symbol() == digit)
                .map(|c| (buf[c].fg, buf[c].modifier));
            assert!(ghost.is_some() && ghost == row, "{size:?}: {number} {ghost:?} {row:?}");
            fgs.insert(format!("{:?}", row.unwrap().0));
        }
        assert_eq!(fgs.len(), 4, "each unit its own colour");
    }
}
#[test]
fn without_colour_every_shape_differs_by_its_glyphs() {
    let run = grown();
    let app = app_of(&run, false);
    for size in SIZES {
        let buf = buffer(&app, size);
        let coloured = cells(buf.area)
            .filter(|&c| ![Color::Reset].contains(&buf[c].fg))
            .count();
        assert_eq!(coloured, 0, "{size:?}: no colour under NO_COLOR");
        let rect = arm_canvas(&app, size);
        let goal = &run.0.preset.goals.labels[run.0.goal as usize];
        assert!(
            cells(rect).any(|c| buf[c].symbol() == goal && buf[c].modifier.contains(Modifier::REVERSED)),
            "{size:?}: the goal's label in reverse video"
        );
        insta::assert_snapshot!(format!("no_colour_arm_{}x{}", size.0, size.1), pane_text(&buf, rect));
    }
}

/// The explorer's first 40 s at the default pace, as the worker sends it:
/// a view every frame (1/30 s), the trail of the last iterations, the app
/// following each view. What the arm pane shows over the last 10 s is
/// measured, not one still.
#[test]
fn the_running_arm_pane_stays_fitted() {
    use alvis_tui::app::{DEFAULT_SPEED, Speed, Update};
    let Speed::PerSecond(speed) = DEFAULT_SPEED else {
        panic!("the default pace is throttled")
    };
    let per_view = (speed / 30).max(1);
    let mut run = common::run("paper");
    let mut trail = Trail::default();
    let mut app = App::new(true);
    let mut shares: Vec<[f64; 2]> = Vec::new();
    for frame in 0..40 * 30 {
        for _ in 0..per_view {
            run.step();
            trail.push(run.tip());
        }
        let view = AlvisView::still(&run, trail.points());
        app.apply(Update::View(Box::new(view)), false);
        if frame >= 30 * 30 && frame % 5 == 0 {
            shares.push([(80, 24), (120, 40)].map(|size| {
                let buf = buffer(&app, size);
                let rect = arm_canvas(&app, size);
                let inked = cells(rect).filter(|&c| buf[c].symbol() != " ").count();
                inked as f64 / f64::from(rect.area())
            }));
        }
    }
    // The tightest frame that never cuts the arm off (fitted afresh each
    // view, jumping with the arm) gives medians of about 0.41 and 0.27; the
    // frame that grew for every far swing and eased back slowly gave 0.11
    // and 0.08.
    for (i, (size, least)) in [("80x24", 0.14), ("120x40", 0.18)].into_iter().enumerate() {
        let mut s: Vec<f64> = shares.iter().map(|v| v[i]).collect();
        s.sort_by(f64::total_cmp);
        let median = s[s.len() / 2];
        assert!(
            median >= least,
            "{size}: the running arm pane's median ink share {median:.3} (worst {:.3}, best {:.3})",
            s[0],
            s[s.len() - 1]
        );
    }
}

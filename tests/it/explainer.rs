//! The explorer's explanations: the forces on the arm, the per-joint panel,
//! the help's explanation page, the whole-run and per-key curves, side by
//! side aligned by goal, at the sizes users run, without colour.

use crate::common;

use alvis_tui::app::{AlvisView, App, ChartMode, View};
use alvis_tui::sim::model::agent::forces::Forces;
use alvis_tui::sim::model::agent::policy::Policy;
use alvis_tui::sim::model::run::{Run, body};
use alvis_tui::ui::render_to_string;
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::style::Modifier;

const SIZES: [(u16, u16); 3] = [(80, 24), (120, 40), (200, 60)];

/// The paper run after `goals` goals and `steps` more iterations.
fn grown(goals: usize, steps: u32) -> Run {
    let mut run = common::run("paper");
    run.run_goals(goals);
    for _ in 0..steps {
        run.step();
    }
    run
}

fn app(view: View) -> App {
    let mut app = App::new(false);
    app.view = Some(view);
    app
}

/// A grown run at an iteration where the do-be pulls and a don't-be pushes.
fn pulled_and_pushed() -> Run {
    let mut run = grown(120, 0);
    loop {
        run.step();
        let t = run.goal as usize;
        let f = Forces::of(&run.alvis, &run.preset.alvis, &body(&run.preset, &run.net), &run.arm, t);
        let strong = |v: &alvis_tui::sim::model::body::robot::Config| v.norm() > 0.05;
        if run.iterations_this_goal > 2 && strong(&f.pull) && strong(&f.push) {
            return run;
        }
    }
}

#[test]
fn a_single_step_shows_the_pull_the_push_and_the_joints() {
    let run = pulled_and_pushed();
    for (w, h) in SIZES {
        let screen = render_to_string(&app(AlvisView::still(&run, Vec::new())), w, h);
        assert!(screen.contains("━▶") && screen.contains("┄»"), "{screen}");
        insta::assert_snapshot!(format!("forces_{w}x{h}"), screen);
    }
}

#[test]
fn the_help_explains_the_panes_and_the_preset() {
    let run = grown(20, 10);
    for (w, h) in SIZES {
        let mut a = app(AlvisView::still(&run, Vec::new()));
        a.help = true;
        a.help_page = 1;
        let screen = render_to_string(&a, w, h);
        assert!(
            screen.contains("what am I looking at") && screen.contains("A don't-be remembers"),
            "{screen}"
        );
        insta::assert_snapshot!(format!("help_explained_{w}x{h}"), screen);
    }
}

#[test]
fn the_whole_run_and_each_key_on_the_chart() {
    let run = grown(300, 0);
    for (w, h) in SIZES {
        for (mode, name) in [
            (ChartMode::Whole, "whole_run"),
            (ChartMode::Keys, "by_key"),
            (ChartMode::First, "first_goals"),
        ] {
            let mut a = app(AlvisView::still(&run, Vec::new()));
            a.chart.mode = mode;
            a.chart.zoom = name == "by_key" && w == 80;
            insta::assert_snapshot!(format!("{name}_{w}x{h}"), render_to_string(&a, w, h));
        }
    }
}

#[test]
fn side_by_side_the_runs_are_aligned_by_goal() {
    let paired = |policy| {
        let (mut preset, net) = common::preset("paper");
        preset.policy = policy;
        let mut run = Run::paired(preset, net);
        run.run_goals(60);
        run
    };
    let (alvis, random) = (paired(Policy::Alvis), paired(Policy::Random));
    for (w, h) in SIZES {
        let mut a = app(AlvisView::still(&alvis, Vec::new()));
        a.partner = Some(AlvisView::still(&random, Vec::new()));
        a.side_by_side = true;
        let screen = render_to_string(&a, w, h);
        assert!(
            screen.contains("ALVIS mean") && screen.contains("RANDOM mean") && screen.contains("random baseline 493")
        );
        if w == 200 {
            assert!(
                screen.contains("ALVIS ⠤ avg of 20 · RANDOM • avg of 20 · ⠒ random baseline"),
                "each line named once: {screen}"
            );
        }
        insta::assert_snapshot!(format!("compare_{w}x{h}"), screen);
    }
}

/// However far ahead ALVIS gets, side by side its recent goals are the
/// ones the random run has also ended: the app tells both workers where the
/// window ends and each draws goals up to it.
#[test]
fn far_ahead_the_faster_run_is_drawn_on_the_slower_run_s_goals() {
    use alvis_tui::app::{Update, Worker};
    let worker = |policy, goals| {
        let (mut preset, net) = common::preset("paper");
        preset.policy = policy;
        let mut run = Run::paired(preset, net);
        run.run_goals(goals);
        Worker::new(run, common::paused_options("far-ahead"))
    };
    let mut workers = [worker(Policy::Alvis, 700), worker(Policy::Random, 200)];
    let mut a = App::new(false);
    a.side_by_side = true;
    for (i, w) in workers.iter().enumerate() {
        a.apply(Update::View(Box::new(w.view())), i > 0);
    }
    let window_end = |v: Option<&View>| {
        let alvis = v.and_then(View::alvis).unwrap();
        alvis.recent_first + alvis.recent_times.len() as u64 - 1
    };
    assert_eq!(
        window_end(a.view.as_ref()),
        700,
        "untold, ALVIS shows its own last goals"
    );
    let command = a.chart.align(a.view.as_ref(), a.partner.as_ref());
    assert_eq!(command, Some(alvis_tui::app::Command::ChartUpTo(200)));
    assert_eq!(a.chart.align(a.view.as_ref(), a.partner.as_ref()), None, "sent once");
    for (i, w) in workers.iter_mut().enumerate() {
        assert!(w.handle(command.clone().unwrap()).is_none());
        a.apply(Update::View(Box::new(w.view())), i > 0);
    }
    for v in [a.view.as_ref(), a.partner.as_ref()] {
        assert_eq!(window_end(v), 200, "each run's window ends at goal 200");
    }
    let screen = render_to_string(&a, 120, 40);
    assert!(
        screen.contains("ALVIS ⠤") && screen.contains("last 200 of 200 goals"),
        "{screen}"
    );
}

#[test]
fn without_colour_the_goal_key_and_the_forces_still_stand_out() {
    let run = pulled_and_pushed();
    let a = app(AlvisView::still(&run, Vec::new()));
    let mut terminal = Terminal::new(TestBackend::new(120, 40)).unwrap();
    terminal.draw(|f| alvis_tui::ui::render(f, &a)).unwrap();
    let buffer = terminal.backend().buffer();
    let label = &run.preset.goals.labels[run.goal as usize];
    let reversed = (0..40).flat_map(|y| (0..60).map(move |x| (x, y))).any(|(x, y)| {
        let cell = &buffer[(x, y)];
        cell.symbol() == label && cell.modifier.contains(Modifier::REVERSED)
    });
    assert!(reversed, "the current goal's label is in reverse video");
    // The push is dotted with a double head, the pull solid with a filled
    // one: the legend shows both shapes.
    let screen = render_to_string(&a, 120, 40);
    assert!(screen.contains("━▶ pull") && screen.contains("┄» push"), "{screen}");
}

/// The row of the first cell in the chart's plot (right of column
/// `from`) that holds `symbol`.
fn row_of(screen: &str, symbol: char, from: usize) -> Option<usize> {
    screen
        .lines()
        .position(|l| l.starts_with('│') && l.chars().skip(from).any(|c| c == symbol))
}

/// The row of the first cell in the chart's plot (right of column `from`)
/// that holds a braille pattern.
fn braille_row(screen: &str, from: usize) -> Option<usize> {
    let braille = |c: char| ('\u{2801}'..='\u{28FF}').contains(&c);
    screen
        .lines()
        .position(|l| l.starts_with('│') && l.chars().skip(from).any(braille))
}

/// The row whose y-axis label (left of the axis line) is `label`.
fn label_row(screen: &str, label: &str) -> Option<usize> {
    screen.lines().position(|l| {
        let axis = l.split('│').nth(1).unwrap_or("");
        axis.trim() == label
    })
}

#[test]
fn the_log_axis_labels_sit_at_their_values() {
    let run = grown(300, 0);
    for (w, h) in SIZES {
        let mut view = AlvisView::still(&run, Vec::new());
        if let alvis_tui::app::SceneView::Alvis(a) = &mut view.scene {
            // Lines at exactly 100 (the baseline) and 1000 (the mean).
            a.random_baseline = 100.0;
            a.mean_time = Some(1000.0);
            a.recent_times.clear();
        }
        let mut a = app(view);
        a.chart.log = true;
        a.chart.zoom = true;
        let screen = render_to_string(&a, w, h);
        let baseline = braille_row(&screen, 8);
        assert_eq!(
            baseline,
            label_row(&screen, "100"),
            "the baseline at 100, {w}x{h}:\n{screen}"
        );
        assert_eq!(
            row_of(&screen, '•', 8),
            label_row(&screen, "1000"),
            "the mean at 1000, {w}x{h}:\n{screen}"
        );
        for label in ["1", "10", "100", "1000", "10k"] {
            assert!(
                label_row(&screen, label).is_some(),
                "{label} on the axis, {w}x{h}:\n{screen}"
            );
        }
        insta::assert_snapshot!(format!("log_chart_{w}x{h}"), screen);
    }
}

#[test]
fn a_mean_in_the_baseline_s_row_still_shows() {
    let run = grown(300, 0);
    for (w, h) in SIZES {
        for log in [false, true] {
            // Every mean from 10% below the baseline to 10% above it: some
            // share the baseline's row of cells, some do not.
            let mut shared = 0;
            for mean in 444..=542 {
                let mut view = AlvisView::still(&run, Vec::new());
                if let alvis_tui::app::SceneView::Alvis(a) = &mut view.scene {
                    a.random_baseline = 493.0;
                    a.mean_time = Some(f64::from(mean));
                    a.recent_times.clear();
                }
                let mut a = app(view);
                a.chart.log = log;
                a.chart.zoom = true;
                let screen = render_to_string(&a, w, h);
                let baseline = braille_row(&screen, 8).expect("the baseline");
                let line = |r: usize| screen.lines().nth(r).unwrap().chars().skip(8).collect::<String>();
                let dots = |r: usize| line(r).matches('•').count();
                let mean_row = row_of(&screen, '•', 8).expect("the mean shows");
                assert!(dots(mean_row) >= 4, "mean {mean}, log {log}, {w}x{h}:\n{screen}");
                if mean_row == baseline {
                    shared += 1;
                    let braille = line(baseline)
                        .chars()
                        .filter(|c| ('\u{2801}'..='\u{28FF}').contains(c))
                        .count();
                    assert!(braille > 2 * dots(baseline), "the baseline still a line:\n{screen}");
                }
            }
            assert!(shared > 0, "some mean shares the baseline's row, log {log}, {w}x{h}");
        }
    }
}

#[test]
fn the_help_s_explanation_opens_in_plain_words_and_scrolls_to_the_formulas() {
    let run = grown(20, 10);
    for (w, h) in SIZES {
        let mut a = app(AlvisView::still(&run, Vec::new()));
        a.help = true;
        a.help_page = 1;
        let top = render_to_string(&a, w, h);
        assert!(top.contains("is told to touch one of"), "{top}");
        a.scroll_help(200);
        alvis_tui::ui::clamp_help(&mut a, ratatui::layout::Rect::new(0, 0, w, h));
        let bottom = render_to_string(&a, w, h);
        assert!(bottom.contains("stalls.)"), "{bottom}");
        if a.help_scroll > 0 {
            assert!(top.contains("↓ more"), "a page that does not fit says so:\n{top}");
        }
        insta::assert_snapshot!(format!("help_scrolled_{w}x{h}"), bottom);
    }
}

/// The time-per-goal pane of `screen`: from its title's row to its bottom
/// border, from its left border on.
fn chart_pane(screen: &str) -> String {
    let lines: Vec<&str> = screen.lines().collect();
    let top = lines
        .iter()
        .position(|l| l.contains("Time per goal") || l.contains("Time/goal"))
        .expect("a chart");
    let title: Vec<char> = lines[top].chars().collect();
    let time = (0..title.len())
        .find(|&i| title[i..].starts_with(&['T', 'i', 'm', 'e']))
        .unwrap();
    let left = (0..time).rev().find(|&i| title[i] == '┌').expect("a border");
    let bottom = (top + 1..lines.len())
        .find(|&r| lines[r].chars().nth(left) == Some('└'))
        .expect("a bottom border");
    lines[top..=bottom]
        .iter()
        .map(|l| l.chars().skip(left).collect::<String>() + "\n")
        .collect()
}

#[test]
fn without_colour_the_chart_s_lines_differ_by_their_glyphs() {
    let run = grown(300, 0);
    for (w, h) in SIZES {
        let a = app(AlvisView::still(&run, Vec::new()));
        let pane = chart_pane(&render_to_string(&a, w, h));
        // Each goal faint dots, the average a braille line, the mean bullets,
        // the baseline a straight braille line of its own: the legend names
        // each by its glyph, in full, in shorter words where the pane is
        // narrow; the title keeps both numbers.
        let legend = pane.lines().last().unwrap();
        for named in ["⠂ each", "⠤ avg", "• mean", "⠒ random "] {
            assert!(legend.contains(named), "{w}x{h}: {named}\n{pane}");
        }
        assert!(pane.lines().next().unwrap().contains("random 493") || pane.contains("random baseline 493"));
        assert!(pane.contains('•'), "{w}x{h}: the mean is drawn\n{pane}");
        insta::assert_snapshot!(format!("no_colour_chart_{w}x{h}"), pane);
    }
}

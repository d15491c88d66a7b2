//! One full explorer frame at 200 x 60 into a `TestBackend`.

use criterion::{Criterion, criterion_group, criterion_main};
use ratatui::Terminal;
use ratatui::backend::TestBackend;

use alvis_tui::app::{AlvisView, App};
use alvis_tui::sim::model::preset::Preset;
use alvis_tui::sim::model::run::Run;
use alvis_tui::ui;

fn frame(c: &mut Criterion) {
    let preset = Preset::builtin("paper").unwrap();
    let net = preset.builtin_network().unwrap();
    let mut run = Run::new(preset, net);
    run.run_goals(200);
    let mut app = App::new(true);
    app.view = Some(AlvisView::still(&run, Vec::new()));
    let mut terminal = Terminal::new(TestBackend::new(200, 60)).unwrap();
    c.bench_function("render_frame_200x60", |b| {
        b.iter(|| terminal.draw(|f| ui::render(f, &app)).unwrap().area);
    });
}

criterion_group!(benches, frame);
criterion_main!(benches);

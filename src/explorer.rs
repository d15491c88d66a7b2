//! The terminal lifecycle and the event loop: the one place that touches
//! crossterm. The simulation runs on its own thread ([`Worker`]); this thread
//! reads keys, takes in the newest view and draws at most ~30 frames a second.

use std::io::IsTerminal;
use std::sync::mpsc::TryRecvError;
use std::time::{Duration, Instant};

use crossterm::event::{
    self, DisableBracketedPaste, DisableMouseCapture, EnableBracketedPaste, EnableMouseCapture, Event, KeyEventKind,
    MouseButton, MouseEventKind,
};
use ratatui::DefaultTerminal;
use ratatui::layout::Rect;

use crate::app::{App, Command, DEFAULT_SPEED, Lens, Link, Options, Pointer};
use crate::cli::SnapshotArgs;
use crate::error::{Error, Result};
use crate::setup::Setup;
use crate::sim::model::agent::policy::Policy;
use crate::sim::model::error::{FieldError, LoadError};
use crate::sim::model::preset::RunMode;
use crate::sim::model::run::Run;
use crate::sim::model::run::journal::Journal;
use crate::sim::store::journal_file::{self, Record, Recorder};
use crate::sim::store::snapshot;
use crate::ui;

const FRAME: Duration = Duration::from_millis(33);

/// True unless `NO_COLOR` is set to something (<https://no-color.org>).
fn colors_wanted() -> bool {
    std::env::var_os("NO_COLOR").is_none_or(|v| v.is_empty())
}

/// The runs to show: `--load`'s snapshot, `--replay`'s journal, a fresh run
/// of the preset, or, side by side, ALVIS and the random baseline posed the
/// same goals; with the journal of the first.
fn runs(setup: Setup, snapshots: &SnapshotArgs, side_by_side: bool) -> Result<(Vec<Run>, Option<Journal>)> {
    if side_by_side {
        let runs = [Policy::Alvis, Policy::Random]
            .into_iter()
            .map(|policy| {
                let mut preset = setup.preset.clone();
                preset.policy = policy;
                preset.mode = RunMode::Alvis;
                Run::paired(preset, setup.net.clone())
            })
            .collect();
        return Ok((runs, None));
    }
    if let Some(path) = &snapshots.replay {
        let replay = journal_file::read(path, snapshots.allow_edited)?;
        if let Some(dropped) = &replay.dropped {
            eprintln!("alvis-tui: {}", crate::report::printable::line(dropped));
        }
        return Ok((vec![replay.journal.origin(replay.net)], Some(replay.journal)));
    }
    Ok(match &snapshots.load {
        Some(path) => {
            let saved = snapshot::load_saved(path, snapshots.allow_edited)?;
            (vec![saved.run], saved.journal)
        }
        None => (vec![Run::new(setup.preset, setup.net)], None),
    })
}

/// Open the explorer on `setup` (or on `--load`'s snapshot; or, with
/// `side_by_side`, ALVIS and the random baseline) until the user quits.
pub(crate) fn run(setup: Setup, snapshots: &SnapshotArgs, side_by_side: bool) -> Result<()> {
    if !std::io::stdout().is_terminal() {
        return Err(Error::NotATerminal);
    }
    // A fresh run is told against the preset as named; a loaded or replayed
    // one against the preset it started from.
    let fresh = snapshots.load.is_none() && snapshots.replay.is_none();
    let named = fresh.then(|| setup.named.clone());
    // Load before touching the terminal, so a bad file is an ordinary error line.
    let (runs, journal) = runs(setup, snapshots, side_by_side)?;
    let mut record = None;
    if let Some(path) = &snapshots.record {
        // Fail here, as an ordinary error line, rather than in the worker.
        if journal.as_ref().map_or(runs[0].total_iterations, |j| j.begins) > 0 {
            let problem =
                "a snapshot saved without a journal cannot be replayed from its preset, so it cannot be recorded";
            return Err(LoadError::invalid(path, FieldError::new("--record", problem)).into());
        }
        // The session's first records are written before the terminal is
        // taken, so a journal that cannot be written is an ordinary error.
        let fresh = || Journal::of(&runs[0]);
        let start = journal.clone().unwrap_or_else(fresh);
        let recorder = Recorder::create(path)?.begin(&Record::session(&start, &runs[0].net))?;
        record = Some(std::sync::Arc::new(std::sync::Mutex::new(Some(recorder))));
    }
    let options = Options {
        snapshot_dir: snapshots.snapshot_dir.clone(),
        paused: snapshots.load.is_some(),
        speed: DEFAULT_SPEED,
        allow_edited: snapshots.allow_edited,
        journal,
        record,
        named,
    };
    let links = runs
        .into_iter()
        .map(|run| Link::spawn(run, options.clone()))
        .collect::<std::io::Result<Vec<_>>>()?;
    let mut terminal = ratatui::try_init()?;
    let _signals = crate::signals::guard_terminal();
    exit_on_panic();
    // Clicks pose goals and drag the target arrow; the wheel zooms a pane
    // and scrolls the help, side by side too (where clicks do nothing, and
    // Shift with the mouse still selects text in most terminals).
    let _ = crossterm::execute!(std::io::stdout(), EnableMouseCapture);
    // A paste arrives as one event, so keys never queue behind a large one
    // in crossterm's reader (crossterm-rs/crossterm#1057).
    let _ = crossterm::execute!(std::io::stdout(), EnableBracketedPaste);
    let mut app = App::new(colors_wanted());
    app.side_by_side = side_by_side;
    let result = event_loop(&mut terminal, &mut app, &links);
    let _ = crossterm::execute!(std::io::stdout(), DisableBracketedPaste, DisableMouseCapture);
    ratatui::restore();
    for link in links {
        if !link.stop() {
            return Err(Error::Worker("stopped by a panic".into()));
        }
    }
    result
}

/// After ratatui's hook has restored the terminal and the message is printed,
/// end the whole process: a panic in either thread must not leave the other
/// drawing on a restored terminal.
fn exit_on_panic() {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let _ = crossterm::execute!(std::io::stdout(), DisableMouseCapture, DisableBracketedPaste);
        previous(info);
        std::process::exit(101);
    }));
}

/// Take in every update waiting from the workers: the first run's into the
/// app's view, the second's (side by side) into its partner.
fn drain(app: &mut App, links: &[Link]) -> Result<bool> {
    let mut changed = false;
    for (i, link) in links.iter().enumerate() {
        loop {
            match link.updates.try_recv() {
                Ok(update) => app.apply(update, i > 0),
                Err(TryRecvError::Empty) => break,
                Err(TryRecvError::Disconnected) => return Err(Error::Worker("stopped unexpectedly".into())),
            }
            changed = true;
        }
    }
    Ok(changed)
}

/// Send a command to every worker.
fn broadcast(links: &[Link], command: &Command) {
    for link in links {
        link.send(command.clone());
    }
}

fn pointer(terminal: &DefaultTerminal, app: &mut App, mouse: crossterm::event::MouseEvent) -> Result<Option<Command>> {
    let size = terminal.size()?;
    let screen = Rect::new(0, 0, size.width, size.height);
    let pointer = match mouse.kind {
        MouseEventKind::ScrollDown | MouseEventKind::ScrollUp if app.help => {
            app.scroll_help(if mouse.kind == MouseEventKind::ScrollDown {
                3
            } else {
                -3
            });
            ui::clamp_help(app, screen);
            return Ok(None);
        }
        MouseEventKind::Down(MouseButton::Left) => Pointer::Press,
        MouseEventKind::Drag(MouseButton::Left) => Pointer::Drag,
        MouseEventKind::Up(MouseButton::Left) => Pointer::Release,
        MouseEventKind::ScrollUp => Pointer::Wheel(Lens::In),
        MouseEventKind::ScrollDown => Pointer::Wheel(Lens::Out),
        _ => return Ok(None),
    };
    let spot = ui::spot_at(screen, app, mouse.column, mouse.row);
    Ok(app.on_pointer(pointer, spot))
}

fn event_loop(terminal: &mut DefaultTerminal, app: &mut App, links: &[Link]) -> Result<()> {
    let mut last_draw = Instant::now().checked_sub(FRAME).unwrap_or_else(Instant::now);
    let mut dirty = true;
    while !app.quit {
        dirty |= drain(app, links)?;
        if std::mem::take(&mut app.suspend) && !crate::signals::suspend() {
            app.tell(crate::app::Notice::CannotSuspend);
        }
        if crate::signals::take_redraw() {
            terminal.clear()?;
            dirty = true;
        }
        if let Some(command) = app.chart.align(app.view.as_ref(), app.partner.as_ref()) {
            broadcast(links, &command);
        }
        dirty |= app.expire(Instant::now());
        if dirty && last_draw.elapsed() >= FRAME {
            terminal.draw(|frame| ui::render(frame, app))?;
            last_draw = Instant::now();
            dirty = false;
        }
        if event::poll(FRAME.saturating_sub(last_draw.elapsed()).max(Duration::from_millis(1)))? {
            let command = match event::read()? {
                Event::Key(key) if key.kind != KeyEventKind::Release => {
                    let command = app.on_key(key);
                    let size = terminal.size()?;
                    ui::clamp_help(app, Rect::new(0, 0, size.width, size.height));
                    command
                }
                Event::Mouse(mouse) => pointer(terminal, app, mouse)?,
                Event::Paste(text) => {
                    app.on_paste(&text);
                    None
                }
                _ => None,
            };
            if let Some(command) = command {
                broadcast(links, &command);
            }
            // A key, a click or a resize: draw again.
            dirty = true;
        }
    }
    Ok(())
}

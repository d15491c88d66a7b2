//! The terminal lifecycle and the event loop: the one place that touches
//! crossterm. The simulation runs on its own thread ([`Worker`]); this thread
//! reads keys, takes in the newest view and draws at most ~30 frames a second.

use std::sync::mpsc::{self, Receiver, Sender, TryRecvError};
use std::time::{Duration, Instant};

use crossterm::event::{
    self, DisableMouseCapture, EnableMouseCapture, Event, KeyEventKind, MouseButton, MouseEventKind,
};
use ratatui::DefaultTerminal;
use ratatui::layout::Rect;

use crate::app::state::{App, Pointer};
use crate::app::view::Speed;
use crate::app::worker::{Command, Options, Update, Worker};
use crate::cli::SnapshotArgs;
use crate::error::{Error, Result};
use crate::setup::Setup;
use crate::sim::run::Run;
use crate::sim::snapshot;
use crate::ui;

const FRAME: Duration = Duration::from_millis(33);

/// True unless `NO_COLOR` is set to something (<https://no-color.org>).
pub fn colors_wanted() -> bool {
    std::env::var_os("NO_COLOR").is_none_or(|v| v.is_empty())
}

/// Open the explorer on `setup` (or on `--load`'s snapshot) until the user quits.
pub fn run(setup: Setup, snapshots: &SnapshotArgs) -> Result<()> {
    // Load before touching the terminal, so a bad file is an ordinary error line.
    let run = match &snapshots.load {
        Some(path) => snapshot::load(path, snapshots.allow_edited)?,
        None => Run::new(setup.preset, setup.net),
    };
    let worker = Worker::new(
        run,
        Options {
            snapshot_dir: snapshots.snapshot_dir.clone(),
            paused: snapshots.load.is_some(),
            speed: Speed::PerSecond(100),
            allow_edited: snapshots.allow_edited,
        },
    );
    let (commands, command_rx) = mpsc::channel();
    let (update_tx, updates) = mpsc::channel();
    let handle = std::thread::Builder::new()
        .name("alvis-sim".into())
        .spawn(move || worker.serve(&command_rx, &update_tx))?;
    let mut terminal = ratatui::try_init()?;
    exit_on_panic();
    // Mouse reports let the target arrow be dragged in reaching mode.
    let _ = crossterm::execute!(std::io::stdout(), EnableMouseCapture);
    let result = event_loop(&mut terminal, &commands, &updates);
    let _ = crossterm::execute!(std::io::stdout(), DisableMouseCapture);
    ratatui::restore();
    let _ = commands.send(Command::Quit);
    drop(commands);
    handle.join().map_err(|_| Error::Worker("stopped by a panic".into()))?;
    result
}

/// After ratatui's hook has restored the terminal and the message is printed,
/// end the whole process: a panic in either thread must not leave the other
/// drawing on a restored terminal.
fn exit_on_panic() {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let _ = crossterm::execute!(std::io::stdout(), DisableMouseCapture);
        previous(info);
        std::process::exit(101);
    }));
}

fn event_loop(terminal: &mut DefaultTerminal, commands: &Sender<Command>, updates: &Receiver<Update>) -> Result<()> {
    let mut app = App::new(colors_wanted());
    let mut last_draw = Instant::now().checked_sub(FRAME).unwrap_or_else(Instant::now);
    let mut dirty = true;
    while !app.quit {
        loop {
            match updates.try_recv() {
                Ok(update) => {
                    app.apply(update);
                    dirty = true;
                }
                Err(TryRecvError::Empty) => break,
                Err(TryRecvError::Disconnected) => return Err(Error::Worker("stopped unexpectedly".into())),
            }
        }
        if dirty && last_draw.elapsed() >= FRAME {
            terminal.draw(|frame| ui::render(frame, &app))?;
            last_draw = Instant::now();
            dirty = false;
        }
        if event::poll(FRAME.saturating_sub(last_draw.elapsed()).max(Duration::from_millis(1)))? {
            match event::read()? {
                Event::Key(key) if key.kind != KeyEventKind::Release => {
                    if let Some(command) = app.on_key(key) {
                        // A worker that is gone shows up as a disconnected update channel.
                        let _ = commands.send(command);
                    }
                    dirty = true;
                }
                Event::Mouse(mouse) => {
                    let pointer = match mouse.kind {
                        MouseEventKind::Down(MouseButton::Left) => Pointer::Press,
                        MouseEventKind::Drag(MouseButton::Left) => Pointer::Drag,
                        MouseEventKind::Up(MouseButton::Left) => Pointer::Release,
                        _ => continue,
                    };
                    let size = terminal.size()?;
                    let screen = Rect::new(0, 0, size.width, size.height);
                    let at = app
                        .view
                        .as_ref()
                        .and_then(|v| ui::reach::world_at(screen, v, mouse.column, mouse.row));
                    if let Some(command) = app.on_pointer(pointer, at) {
                        let _ = commands.send(command);
                    }
                    dirty = true;
                }
                Event::Resize(..) => dirty = true,
                _ => {}
            }
        }
    }
    Ok(())
}

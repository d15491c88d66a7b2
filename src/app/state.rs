//! The UI side of the explorer: the newest view from the worker (two side by
//! side), the help overlay, the load prompt, the latest notice and the mouse
//! drag. Key presses become worker commands here through the key table,
//! testable without a terminal.

use std::time::{Duration, Instant};

use super::chart::ChartView;
use super::focus;
use super::framing::{Frames, Lens, Pane};
use super::prompt::Prompt;
use super::protocol::{Command, Notice, Screen, Update};
use super::view::SceneKind;
use super::view::View;

/// The explorer's state.
#[derive(Clone, Debug, PartialEq)]
// Each flag is an independent piece of what the screen shows.
#[allow(clippy::struct_excessive_bools)]
pub struct App {
    /// The newest view of the run.
    pub view: Option<View>,
    /// Side by side: the newest view of the second run (the random baseline
    /// on the same goals).
    pub partner: Option<View>,
    /// Whether two runs are shown side by side.
    pub side_by_side: bool,
    /// Help overlay open.
    pub help: bool,
    /// The help's page: the keys, or what the panes show.
    pub help_page: usize,
    /// How far the help is scrolled.
    pub help_scroll: u16,
    /// The load prompt, while it is open.
    pub prompt: Option<Prompt>,
    /// The latest notice of each run, until it expires.
    pub messages: Vec<Message>,
    /// The user asked to leave.
    pub quit: bool,
    /// The user asked to stop to the shell (`^Z`); the front end does it.
    pub suspend: bool,
    /// Colours on (off under `NO_COLOR`).
    pub color: bool,
    /// While the mouse drags an end of the target arrow: the tail or not.
    pub dragging: Option<bool>,
    /// The live parameter panel, while it is open.
    pub panel: Option<super::panel::Panel>,
    /// The go-to prompt's text (an iteration, or `g` and a goal), while it
    /// is open.
    pub goto: Option<String>,
    /// How the time-per-goal pane shows the run.
    pub chart: ChartView,
    /// The iteration of the last goal's end told on the message line, per
    /// run (the first, the second side by side).
    pub heard: [Option<u64>; 2],
    /// How each pane frames the plane.
    pub frames: Frames,
}

/// How long a notice stays on the message line.
pub const MESSAGE_TIME: Duration = Duration::from_secs(4);

/// A notice on the message line, whose it is, and since when.
#[derive(Clone, Debug, PartialEq)]
pub struct Message {
    /// What happened.
    pub notice: Notice,
    /// From the second run side by side.
    pub from_partner: bool,
    /// When it arrived.
    pub since: Instant,
}

/// What the mouse did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pointer {
    /// The left button went down.
    Press,
    /// The mouse moved with the left button down.
    Drag,
    /// The left button came up.
    Release,
    /// The wheel turned: in or out.
    Wheel(Lens),
}

/// What the mouse points at in a pane showing the plane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spot {
    /// The pane.
    pub pane: Pane,
    /// The point of the plane under the cell.
    pub at: (f64, f64),
    /// The key whose label or region is under the cell, if any.
    pub key: Option<usize>,
}

impl App {
    /// An explorer with no view yet.
    pub fn new(color: bool) -> Self {
        Self {
            view: None,
            partner: None,
            side_by_side: false,
            help: false,
            help_page: 0,
            help_scroll: 0,
            prompt: None,
            messages: Vec::new(),
            quit: false,
            suspend: false,
            color,
            dragging: None,
            panel: None,
            goto: None,
            chart: ChartView::default(),
            heard: [None; 2],
            frames: Frames::default(),
        }
    }

    /// The screen on show, whose keys act.
    pub fn screen(&self) -> Screen {
        match self.view.as_ref().map(View::kind) {
            _ if self.side_by_side => Screen::Compare,
            Some(SceneKind::Reach) => Screen::Reach,
            _ => Screen::Alvis,
        }
    }

    /// A mouse event over the screen, with what it points at when it is
    /// inside a pane showing the plane. The wheel zooms the pane under it.
    /// On the ALVIS screen a press on a key poses its goal. In reaching mode
    /// a press picks the nearer end of the target arrow and puts it there; a
    /// drag moves it.
    pub fn on_pointer(&mut self, pointer: Pointer, spot: Option<Spot>) -> Option<Command> {
        if let Pointer::Wheel(lens) = pointer {
            // Under the help overlay the panes are hidden: nothing to zoom.
            if let Some(spot) = spot.filter(|_| !self.help) {
                self.frames.of_mut(spot.pane).lens(lens);
            }
            return None;
        }
        let view = self.view.as_ref()?;
        if self.screen() == Screen::Alvis {
            let goal = spot.filter(|s| pointer == Pointer::Press && s.pane == Pane::Arm)?.key?;
            return Some(Command::PoseGoal(goal as u32));
        }
        let reach = view.reach().filter(|_| self.screen() == Screen::Reach)?;
        match (pointer, spot.map(|s| s.at)) {
            (Pointer::Press, Some(p)) => {
                let dist = |q: (f64, f64)| (q.0 - p.0).hypot(q.1 - p.1);
                let tail = dist(reach.tail) < dist(reach.head);
                self.dragging = Some(tail);
                Some(Command::PlaceArrow { tail, at: p })
            }
            (Pointer::Drag, Some(p)) => self.dragging.map(|tail| Command::PlaceArrow { tail, at: p }),
            (Pointer::Release, _) => {
                self.dragging = None;
                None
            }
            _ => None,
        }
    }

    /// Frame the panes of a new view: the arm, do-be and don't-be panes of
    /// the first run, the arm pane of the second. A new scene starts afresh.
    fn frame(&mut self, view: &View, from_partner: bool) {
        let old = if from_partner { &self.partner } else { &self.view };
        if old.as_ref().is_some_and(|v| v.kind() != view.kind()) {
            self.frames = Frames::default();
        }
        let panes: &[Pane] = if from_partner {
            &[Pane::Partner]
        } else {
            &[Pane::Arm, Pane::DoBe, Pane::DontBe]
        };
        for &pane in panes {
            let target = focus::target(view, pane);
            let framing = self.frames.of_mut(pane);
            framing.follow(&target);
            if let (Some(alvis), Pane::Arm | Pane::Partner) = (view.alvis(), pane) {
                framing.follow_arrows(focus::arrows(alvis, view.trunk.anchor), &target);
            }
        }
    }

    /// Take in what the worker sent; `from_partner` for the second run side
    /// by side.
    pub fn apply(&mut self, update: Update, from_partner: bool) {
        match update {
            Update::View(view) => self.see(*view, from_partner),
            Update::Notice(Notice::Snapshots(files)) => {
                if let Some(prompt) = self.prompt.as_mut() {
                    prompt.files = files;
                }
            }
            Update::Notice(notice) => self.show(notice, from_partner),
        }
    }

    /// A new view of a run: the notices it makes untrue go, and a goal that
    /// ended since the last view is told.
    fn see(&mut self, view: View, from_partner: bool) {
        self.frame(&view, from_partner);
        if let Some(alvis) = view.alvis() {
            let now = alvis.total_iterations;
            self.messages
                .retain(|m| m.from_partner != from_partner || m.notice.holds_at(now));
            let heard = &mut self.heard[usize::from(from_partner)];
            if let Some(ending) = alvis.ending.as_ref().filter(|e| Some(e.at) != *heard && e.at <= now) {
                *heard = Some(ending.at);
                let notice = Notice::Ended(ending.clone());
                self.show(notice, from_partner);
            }
        }
        if from_partner {
            self.partner = Some(view);
        } else {
            self.view = Some(view);
        }
    }

    /// Show a notice of the explorer's own on the message line.
    pub(crate) fn tell(&mut self, notice: Notice) {
        self.show(notice, false);
    }

    /// Show `notice` in place of its run's last one.
    fn show(&mut self, notice: Notice, from_partner: bool) {
        self.messages.retain(|m| m.from_partner != from_partner);
        self.messages.push(Message {
            notice,
            from_partner,
            since: Instant::now(),
        });
        self.messages.sort_by_key(|m| m.from_partner);
    }

    /// Forget the notices older than [`MESSAGE_TIME`] at `now`; true when
    /// one went.
    pub fn expire(&mut self, now: Instant) -> bool {
        let before = self.messages.len();
        self.messages.retain(|m| now.duration_since(m.since) < MESSAGE_TIME);
        self.messages.len() != before
    }

    /// The newest notice, if any.
    pub fn notice(&self) -> Option<&Notice> {
        self.messages.iter().max_by_key(|m| m.since).map(|m| &m.notice)
    }
}

#[cfg(test)]
mod tests {
    use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

    use super::*;
    use crate::app::view::AlvisView;
    use crate::sim::model::preset::Preset;
    use crate::sim::model::run::Run;

    fn key(code: KeyCode) -> KeyEvent {
        KeyEvent::new(code, KeyModifiers::NONE)
    }

    fn view() -> View {
        let preset = Preset::builtin("paper").unwrap();
        let net = preset.builtin_network().unwrap();
        AlvisView::still(&Run::new(preset, net), Vec::new())
    }

    #[test]
    fn views_go_to_their_run_and_notices_say_whose_they_are() {
        let mut app = App::new(true);
        let (mine, theirs) = (view(), view());
        app.apply(Update::View(Box::new(mine.clone())), false);
        assert_eq!(app.view.as_ref(), Some(&mine));
        assert_eq!(app.partner, None);
        app.apply(Update::View(Box::new(theirs.clone())), true);
        assert_eq!(app.partner.as_ref(), Some(&theirs));
        app.apply(Update::Notice(Notice::AtFirstIteration), true);
        app.apply(Update::Notice(Notice::BackTo(3)), false);
        let shown: Vec<(&Notice, bool)> = app.messages.iter().map(|m| (&m.notice, m.from_partner)).collect();
        assert_eq!(shown, [(&Notice::BackTo(3), false), (&Notice::AtFirstIteration, true)]);
        assert!(!app.expire(Instant::now()));
        assert!(app.expire(Instant::now() + MESSAGE_TIME));
        assert!(app.messages.is_empty(), "notices expire");
    }

    #[test]
    fn a_key_label_or_a_click_on_a_key_poses_its_goal() {
        let mut app = App::new(true);
        app.view = Some(view());
        assert_eq!(app.on_key(key(KeyCode::Char('5'))), Some(Command::PoseGoal(4)));
        assert_eq!(app.on_key(key(KeyCode::Char('#'))), Some(Command::PoseGoal(11)));
        let centre = app.view.as_ref().unwrap().goals.region(2).center;
        let spot = |pane, key| Some(Spot { pane, at: centre, key });
        assert_eq!(
            app.on_pointer(Pointer::Press, spot(Pane::Arm, Some(2))),
            Some(Command::PoseGoal(2))
        );
        assert_eq!(
            app.on_pointer(Pointer::Drag, spot(Pane::Arm, Some(2))),
            None,
            "only a press poses"
        );
        assert_eq!(
            app.on_pointer(Pointer::Press, spot(Pane::Arm, None)),
            None,
            "off the keys"
        );
        assert_eq!(
            app.on_pointer(Pointer::Press, spot(Pane::DoBe, Some(2))),
            None,
            "only in the arm pane"
        );
        assert_eq!(app.on_pointer(Pointer::Wheel(Lens::In), spot(Pane::DoBe, None)), None);
        assert!(
            app.frames.do_be.zoomed() && !app.frames.arm.zoomed(),
            "the wheel zooms the pane under it"
        );
    }

    #[test]
    fn keys_of_another_screen_say_so() {
        let mut app = App::new(true);
        app.side_by_side = true;
        assert_eq!(app.on_key(key(KeyCode::Char('p'))), None);
        assert_eq!(app.notice(), Some(&Notice::NotOnThisScreen(Screen::Compare)));
        assert_eq!(app.on_key(key(KeyCode::Char(' '))), Some(Command::TogglePause));
    }
}

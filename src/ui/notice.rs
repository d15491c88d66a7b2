//! The words for each notice the worker or the app raises.

use super::narration::{ended, grouped};
use crate::app::{Notice, SceneKind, Screen};
use crate::sim::model::reaching::Errors;
use crate::sim::model::run::bins::KEEP;

/// What the message line says for `notice`.
pub fn text(notice: &Notice) -> String {
    match notice {
        Notice::Saved(path) => format!("saved {}", path.display()),
        Notice::SaveFailed(reason) => format!("save failed: {reason}"),
        Notice::Loaded { path, own_preset } => {
            let note = own_preset.as_ref().map_or(String::new(), |name| {
                format!(" (its own preset '{name}' replaces the current one)")
            });
            format!("loaded {}{note}", path.display())
        }
        Notice::LoadFailed(reason) => format!("load failed: {reason}"),
        Notice::Stopped(reason) => format!("stopped: {reason}"),
        Notice::Snapshots(files) => format!("{} snapshots", files.len()),
        Notice::Reset { preset, seed } => format!("reset: preset '{preset}', seed {seed}"),
        Notice::Policy(policy) => format!("policy: {policy}"),
        Notice::Posed(label) => {
            format!("goal posed: \"touch {label}\" (the interrupted goal counts for no time per goal)")
        }
        Notice::NoSuchGoal(label) => format!("this preset has no goal \"{label}\""),
        Notice::Scene(SceneKind::Reach) => "mode: reaching through the network (Figures 2 and 3)".into(),
        Notice::Scene(SceneKind::Alvis) => "mode: ALVIS".into(),
        Notice::AtFirstIteration => "already at the first iteration".into(),
        Notice::BackTo(iteration) => format!("back to iteration {iteration}"),
        Notice::TimelineStarts { at, folded: false } => format!(
            "the timeline starts at iteration {} (the loaded snapshot)",
            grouped(*at)
        ),
        Notice::TimelineStarts { at, folded: true } => format!(
            "the timeline starts at iteration {}: older goals are folded, the newest {} kept",
            grouped(*at),
            grouped(KEEP as u64)
        ),
        Notice::At { iteration, now } if iteration == now => format!("at iteration {}: now", grouped(*now)),
        Notice::At { iteration, now } => format!(
            "at iteration {} of {}: → replays it as it was, a change starts a new branch",
            grouped(*iteration),
            grouped(*now)
        ),
        Notice::NoGoalThere => "no goal ended there".into(),
        Notice::Set(assignment) => format!("set {assignment} (from the next iteration)"),
        Notice::Refused(reason) => format!("refused: {reason}"),
        Notice::Restored(0) => "every parameter already has the preset's value".into(),
        Notice::Restored(n) => format!("{n} parameters back to the preset's values"),
        Notice::Branched { at, then } => format!("new branch from iteration {}: {}", grouped(*at), text(then)),
        Notice::RecordFailed(reason) => format!("recording stopped: {reason}"),
        Notice::Ended(ending) => ended(ending),
        _ => screens(notice),
    }
}

/// The words for a key that does not act here and for reaching's notices.
fn screens(notice: &Notice) -> String {
    match notice {
        Notice::NotWhileReaching => "stepping back is for the ALVIS run (m switches)".into(),
        Notice::NotOnThisScreen(Screen::Compare) => "not while two runs are side by side".into(),
        Notice::NotATarget(text) => {
            format!("'{text}' is neither an iteration (1234) nor a goal (g12); mend it or Esc")
        }
        Notice::CannotSuspend => {
            "^Z ignored: no job-control shell started the explorer to bring it back with fg".into()
        }
        Notice::NotOnThisScreen(Screen::Reach) => "not while reaching (m goes back to ALVIS)".into(),
        Notice::NotOnThisScreen(Screen::Alvis) => "that key is for reaching (m switches)".into(),
        Notice::ReachRestarted => "reach restarted: the preset's start and target".into(),
        Notice::ArrowHasNoPose => "a moved arrow has no pose: errors on the arrow only".into(),
        Notice::NoPoseForArrow => "no pose of the arm puts a and b on this arrow: errors stay on the arrow".into(),
        Notice::Errors(Errors::Arrow) => "errors: the arrow (a and b)".into(),
        Notice::Errors(Errors::AllJoints) => "errors: every joint of the pose".into(),
        _ => unreachable!("every other notice is worded by `text`"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_grouped_in_thousands() {
        assert_eq!(grouped(7), "7");
        assert_eq!(grouped(2304), "2,304");
        assert_eq!(grouped(1_000_000), "1,000,000");
    }
}

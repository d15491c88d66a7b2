//! Figure 4 told one iteration at a time: which don't-be won step 2 and by
//! how much, how far step 4 moved the arm and what cut the move, and what
//! step 5 or 6 did to the strengths, in the words the panes use. Stepping
//! through ten iterations reads like the paper's account of Figure 5: the
//! winners change, each moves towards the arm and grows stronger, until the
//! arm is pushed elsewhere.

use crate::app::{Ending, Iteration, Learner, Push};

/// The narration of `story` in at most `width` characters: its parts in
/// order of weight, as many as fit.
pub fn line(story: &Iteration, width: usize) -> String {
    let mut text = format!(" iteration {}:", grouped(story.at));
    for (i, part) in parts(story).into_iter().enumerate() {
        let sep = if i == 0 { " " } else { "; " };
        if i > 0 && text.chars().count() + sep.len() + part.chars().count() > width {
            break;
        }
        text.push_str(sep);
        text.push_str(&part);
    }
    text
}

/// What the iteration did, most telling first: a goal's end, then who
/// won step 2, the move, and the reinforcement of step 6.
pub fn parts(story: &Iteration) -> Vec<String> {
    if story.stalled() {
        return vec![STALLED.to_string()];
    }
    let mut parts: Vec<String> = story.ending.iter().map(ended).collect();
    match &story.push {
        Some(push) => parts.push(won(push)),
        None => parts.push("a random step in ±q per joint".into()),
    }
    parts.push(moved(story));
    if let (None, Some(push)) = (&story.ending, &story.push) {
        parts.push(failed(push, story.pull));
        parts.push(pulled(story.pull));
    }
    parts
}

/// The literal reading's stall, said where the screen shows it.
pub const STALLED: &str = "stalled: the winning don't-be's output weights sit on the arm, so its push is 0 and every Δθ is 0 (Figure 4 as printed; see help, ? then Tab)";

fn won(push: &Push) -> String {
    let others = match push.runner_up {
        Some((i, d)) => format!(", next {} at {}", i + 1, short(d)),
        None => String::new(),
    };
    format!(
        "don't-be [{}] won step 2 (d {}{others}) and pushes",
        push.winner + 1,
        short(push.activation)
    )
}

fn moved(story: &Iteration) -> String {
    let mut cuts = Vec::new();
    if story.clipped > 0 {
        cuts.push(format!("{} clipped at ±q", joints(story.clipped)));
    }
    if story.at_limit > 0 {
        cuts.push(format!("{} at a limit", joints(story.at_limit)));
    }
    let cuts = if cuts.is_empty() {
        String::new()
    } else {
        format!(", {}", cuts.join(", "))
    };
    format!(
        "the tip moved {} (largest Δθ {}{cuts})",
        short(story.moved),
        short(story.largest)
    )
}

fn joints(n: usize) -> String {
    if n == 1 {
        "1 joint".into()
    } else {
        format!("{n} joints")
    }
}

/// Step 6: the goal was not met.
fn failed(push: &Push, pull: (f64, f64)) -> String {
    let weaker = if pull.0 > 0.0 { ", the do-be weaker" } else { "" };
    format!(
        "not there: [{}] moved {} towards the arm (η of the way), s⁻ {} → {}{weaker}",
        push.winner + 1,
        short(push.moved),
        short(push.strength.0),
        short(push.strength.1)
    )
}

fn pulled((before, after): (f64, f64)) -> String {
    if before > 0.0 {
        format!("the do-be pulled, s⁺ {} → {}", short(before), short(after))
    } else {
        "no pull: s⁺ is 0, this goal has not been touched".into()
    }
}

/// A goal's end as the message line says it.
pub fn ended(ending: &Ending) -> String {
    let (label, record) = (&ending.label, ending.record);
    if record.capped {
        return format!(
            "gave up on {label} after {} iterations (the cap; the mean counts them)",
            grouped(record.iterations)
        );
    }
    let (from, to) = (short(ending.strength.0), short(ending.strength.1));
    let learnt = match ending.learner {
        Learner::DoBe => format!("the do-be now holds this pose, strength {from} → {to}"),
        Learner::DoBeRemedy => format!("the do-be moved towards this pose, strength {from} → {to}"),
        Learner::GoalNetwork => format!("the goal network learns this pose, strength {from} → {to}"),
        Learner::Nothing => "the random baseline learns nothing from it".into(),
    };
    format!("touched {label} in {}; {learnt}", iterations(record.iterations))
}

/// `n` iterations in words: "1 iteration", "1,139 iterations".
fn iterations(n: u64) -> String {
    if n == 1 {
        "1 iteration".into()
    } else {
        format!("{} iterations", grouped(n))
    }
}

/// A number in few characters: 0, 4.2e-3, 0.155, 0.62, 1.0, 4.25, 1,139.
fn short(v: f64) -> String {
    let trimmed = |mut s: String| {
        while s.ends_with('0') && !s.ends_with(".0") {
            s.pop();
        }
        s
    };
    match v.abs() {
        0.0 => "0".into(),
        a if a < 0.01 => format!("{v:.1e}"),
        a if a < 1.0 => trimmed(format!("{v:.3}")),
        a if a < 10.0 => trimmed(format!("{v:.2}")),
        a if a < 1000.0 => format!("{v:.1}"),
        _ => grouped(v.round() as u64),
    }
}

/// `2304` as `2,304`.
pub fn grouped(n: u64) -> String {
    let digits = n.to_string();
    let mut out = String::with_capacity(digits.len() + digits.len() / 3);
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(c);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::model::run::GoalRecord;

    fn story() -> Iteration {
        Iteration {
            at: 1234,
            label: "5".into(),
            push: Some(Push {
                winner: 2,
                activation: 0.62,
                runner_up: Some((1, 0.41)),
                strength: (0.41, 0.52),
                moved: 0.012,
            }),
            pull: (0.0, 0.0),
            moved: 0.018,
            largest: 0.155,
            clipped: 2,
            at_limit: 0,
            ending: None,
        }
    }

    #[test]
    fn a_step_says_who_won_the_move_and_the_strengths_and_fits_its_width() {
        let wide = line(&story(), 400);
        assert_eq!(
            wide,
            " iteration 1,234: don't-be [3] won step 2 (d 0.62, next 2 at 0.41) and pushes; the tip moved 0.018 (largest Δθ 0.155, 2 joints clipped at ±q); not there: [3] moved 0.012 towards the arm (η of the way), s⁻ 0.41 → 0.52; no pull: s⁺ is 0, this goal has not been touched"
        );
        let narrow = line(&story(), 80);
        assert!(
            narrow.chars().count() <= 80 && narrow.contains("won step 2"),
            "{narrow}"
        );
    }

    #[test]
    fn endings_say_the_time_and_what_learnt() {
        let record = GoalRecord {
            goal: 4,
            iterations: 1139,
            capped: false,
            interrupted: false,
        };
        let mut ending = Ending {
            label: "5".into(),
            record,
            at: 9000,
            learner: Learner::DoBe,
            strength: (0.0, 1.0),
        };
        assert_eq!(
            ended(&ending),
            "touched 5 in 1,139 iterations; the do-be now holds this pose, strength 0 → 1.0"
        );
        ending.record = GoalRecord {
            iterations: 10_000,
            capped: true,
            ..record
        };
        assert!(ended(&ending).starts_with("gave up on 5 after 10,000 iterations"));
        ending.record = GoalRecord {
            iterations: 1,
            ..record
        };
        assert!(ended(&ending).starts_with("touched 5 in 1 iteration; "));
        let stalled = Iteration {
            largest: 0.0,
            ..story()
        };
        assert!(line(&stalled, 400).contains("stalled: the winning don't-be's output weights"));
    }
}

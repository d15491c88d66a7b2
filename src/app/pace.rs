//! How fast the worker goes: the speed ladder of `+` and `-`, the budget of
//! iterations a throttled speed allows since the last look, and the measured
//! rate the status line shows.

use std::time::{Duration, Instant};

/// Simulation speed: iterations per second, or as fast as possible.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Speed {
    /// At most this many iterations per second.
    PerSecond(u32),
    /// As fast as the worker can go.
    Unthrottled,
}

/// The speed ladder of `+` and `-`.
pub const SPEEDS: [Speed; 7] = [
    Speed::PerSecond(1),
    Speed::PerSecond(10),
    Speed::PerSecond(100),
    Speed::PerSecond(1_000),
    Speed::PerSecond(10_000),
    Speed::PerSecond(100_000),
    Speed::Unthrottled,
];

/// The explorer's starting speed: fast enough that within its first minute
/// the time-per-goal chart shows the run's mean clearly below the random
/// baseline (tests/it/learning.rs runs that minute headless), slow enough that
/// `-` twice reaches single moves a person can follow (10/s).
pub const DEFAULT_SPEED: Speed = Speed::PerSecond(1_000);

/// Iterations between two looks at the command channel when unthrottled.
pub const BATCH: u32 = 2048;

impl Speed {
    fn index(self) -> usize {
        SPEEDS.iter().position(|s| *s == self).unwrap_or(SPEEDS.len() - 1)
    }

    /// One step up the ladder.
    #[must_use]
    pub fn faster(self) -> Self {
        SPEEDS[(self.index() + 1).min(SPEEDS.len() - 1)]
    }

    /// One step down the ladder.
    #[must_use]
    pub fn slower(self) -> Self {
        SPEEDS[self.index().saturating_sub(1)]
    }

    /// As the status line shows it.
    pub fn label(self) -> String {
        match self {
            Speed::PerSecond(n) if n >= 1000 => format!("{}k/s", n / 1000),
            Speed::PerSecond(n) => format!("{n}/s"),
            Speed::Unthrottled => "max".to_string(),
        }
    }
}

/// The iterations a speed allows as time passes.
#[derive(Debug)]
pub struct Pacer {
    budget: f64,
    last_tick: Instant,
}

impl Default for Pacer {
    fn default() -> Self {
        Self {
            budget: 0.0,
            last_tick: Instant::now(),
        }
    }
}

impl Pacer {
    /// Start counting from now (after a pause, or a change of scene).
    pub fn restart(&mut self) {
        self.last_tick = Instant::now();
    }

    /// How many iterations `speed` allows now: the time since the last call
    /// times the rate, at most one second's worth.
    pub fn due(&mut self, speed: Speed) -> u32 {
        let now = Instant::now();
        let elapsed = now.duration_since(self.last_tick).as_secs_f64();
        self.last_tick = now;
        match speed {
            Speed::Unthrottled => BATCH,
            Speed::PerSecond(rate) => {
                // At most a second's worth, and never more than a batch
                // between two looks at the commands.
                self.budget = (self.budget + elapsed * f64::from(rate)).min(f64::from(rate).max(1.0));
                let n = self.budget.floor().min(f64::from(BATCH));
                self.budget -= n;
                n as u32
            }
        }
    }
}

/// Iterations per second over the last half second or so.
#[derive(Debug)]
pub struct RateMeter {
    since: Instant,
    count: u64,
    rate: f64,
}

impl Default for RateMeter {
    fn default() -> Self {
        Self {
            since: Instant::now(),
            count: 0,
            rate: 0.0,
        }
    }
}

impl RateMeter {
    /// Count `n` more iterations.
    pub fn add(&mut self, n: u64) {
        self.count += n;
        let elapsed = self.since.elapsed();
        if elapsed >= Duration::from_millis(500) {
            self.rate = self.count as f64 / elapsed.as_secs_f64();
            self.count = 0;
            self.since = Instant::now();
        }
    }

    /// The latest measured rate.
    pub fn rate(&self) -> f64 {
        self.rate
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_speed_ladder_stops_at_both_ends() {
        assert_eq!(Speed::PerSecond(1).slower(), Speed::PerSecond(1));
        assert_eq!(Speed::PerSecond(1).faster(), Speed::PerSecond(10));
        assert_eq!(Speed::PerSecond(1000).faster(), Speed::PerSecond(10_000));
        assert_eq!(Speed::PerSecond(100_000).faster(), Speed::Unthrottled);
        assert_eq!(Speed::Unthrottled.faster(), Speed::Unthrottled);
        assert_eq!(Speed::Unthrottled.slower(), Speed::PerSecond(100_000));
        assert_eq!(Speed::PerSecond(10_000).label(), "10k/s");
    }

    #[test]
    fn a_throttled_speed_allows_at_most_a_second_of_iterations() {
        let mut pacer = Pacer {
            budget: 0.0,
            last_tick: Instant::now().checked_sub(Duration::from_secs(5)).unwrap(),
        };
        assert_eq!(pacer.due(Speed::PerSecond(10)), 10);
        assert_eq!(pacer.due(Speed::Unthrottled), BATCH);
    }
}

//! When planning work stops: a deterministic budget (iterations), the first solution (for
//! anytime planners), and a deadline that only caps the run.

use std::time::{Duration, Instant};

/// Why work stopped before it was done.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stop {
    /// The iteration budget was spent (deterministic).
    Budget,
    /// The deadline passed (depends on the machine: the output says so).
    Deadline,
}

/// Any of a deadline, an iteration budget, and (for anytime planners) the first solution.
#[derive(Debug, Clone, Copy)]
pub struct Termination {
    deadline: Option<Instant>,
    max_iterations: Option<u64>,
    first_solution: bool,
}

impl Termination {
    /// Never stops by itself; combine with the builders below.
    pub fn none() -> Termination {
        Termination {
            deadline: None,
            max_iterations: None,
            first_solution: false,
        }
    }

    /// Stop `seconds` from now (a limit too far away to represent is no limit).
    pub fn time_limit(self, seconds: f64) -> Termination {
        Termination {
            deadline: Duration::try_from_secs_f64(seconds.max(0.0))
                .ok()
                .and_then(|d| Instant::now().checked_add(d)),
            ..self
        }
    }

    /// The same deadline, without the iteration budget or the first-solution rule: for the
    /// work that follows a search.
    pub fn deadline_only(&self) -> Termination {
        Termination {
            deadline: self.deadline,
            ..Termination::none()
        }
    }

    /// Also stop after `n` iterations (deterministic).
    pub fn iterations(self, n: u64) -> Termination {
        Termination {
            max_iterations: Some(n),
            ..self
        }
    }

    /// Anytime planners stop at their first solution.
    pub fn first_solution(self) -> Termination {
        Termination {
            first_solution: true,
            ..self
        }
    }

    /// Whether anytime planners stop at their first solution.
    pub fn stops_at_first_solution(&self) -> bool {
        self.first_solution
    }

    /// The iteration budget, if any.
    pub fn max_iterations(&self) -> Option<u64> {
        self.max_iterations
    }

    /// The deadline, if any.
    pub fn deadline(&self) -> Option<Instant> {
        self.deadline
    }

    /// Whether the deadline, if any, has passed.
    pub fn out_of_time(&self) -> bool {
        self.deadline.is_some_and(|d| Instant::now() >= d)
    }

    /// Whether to stop before iteration number `iteration` (0-based), and why.
    pub fn stop(&self, iteration: u64) -> Option<Stop> {
        if self.max_iterations.is_some_and(|n| iteration >= n) {
            Some(Stop::Budget)
        } else if self.out_of_time() {
            Some(Stop::Deadline)
        } else {
            None
        }
    }
}

//! Choosing the deformation along a clamped-end trajectory (the paper's Section 5.2):
//! dynamic programming over a (delta, phi) lattice at each step of the trajectory, for
//! the least cost (the objective's, e.g. the curvature energy) along the way, with every
//! state and motion valid.

use super::{OptimizationObjective, Termination};
use crate::space::{Config, Deformations, Interval, StateSpace, densify};
use crate::validity::Validity;

/// Lattice values per axis of (delta, phi).
const LATTICE: usize = 7;

/// One candidate deformation at a step: the configuration and its state cost.
#[derive(Clone, Copy)]
struct Candidate {
    q: Config,
    cost: f64,
}

/// Re-chooses `delta` and `phi` along the clamped-end trajectory of `path` (resampled at
/// most `spacing` apart) to lower the objective's cost, keeping the clamped end's motion
/// (and, for an object held at both ends, the path's own span), the start and the goal.
/// Each step may keep the path's own deformation or move to a
/// lattice value next to the previous one; only valid states and motions are used, and
/// the path's own deformations are always a valid choice, so the result is never worse
/// than the input (by this cost) and never collides. The work is bounded (`7 x 7`
/// candidates per step); `None` when `termination`'s deadline passes first.
pub fn lower_energy(
    space: &impl StateSpace,
    validity: &mut impl Validity,
    objective: &dyn OptimizationObjective,
    path: &[Config],
    Deformations { delta, phi, .. }: Deformations,
    spacing: f64,
    termination: &Termination,
) -> Option<Vec<Config>> {
    if path.len() < 2 {
        return Some(path.to_vec());
    }
    let steps = densify(space, path, spacing);
    let lattice = |i: usize, r: Interval| r.min + r.width() * i as f64 / (LATTICE - 1) as f64;
    let (cell_delta, cell_phi) = (
        delta.width() / (LATTICE - 1) as f64,
        phi.width() / (LATTICE - 1) as f64,
    );
    let candidate = |q: Config| Candidate {
        q,
        cost: objective.state_cost(&q),
    };

    let last = steps.len() - 1;
    let mut layers: Vec<Vec<Candidate>> = Vec::with_capacity(steps.len());
    for (k, own) in steps.iter().enumerate() {
        if termination.out_of_time() {
            return None;
        }
        let mut layer = vec![candidate(*own)];
        if k != 0 && k != last {
            for i in 0..LATTICE {
                for j in 0..LATTICE {
                    let q = Config {
                        delta: lattice(i, delta),
                        phi: lattice(j, phi),
                        ..*own
                    };
                    if validity.is_valid(&q) {
                        layer.push(candidate(q));
                    }
                }
            }
        }
        layers.push(layer);
    }

    // best[k][c]: least cost to reach candidate c of step k; from[k][c]: its predecessor.
    let mut best = vec![Vec::new(); steps.len()];
    let mut from = vec![Vec::new(); steps.len()];
    best[0] = vec![0.0];
    from[0] = vec![0];
    for k in 1..steps.len() {
        if termination.out_of_time() {
            return None;
        }
        best[k] = vec![f64::INFINITY; layers[k].len()];
        from[k] = vec![usize::MAX; layers[k].len()];
        for (b, cb) in layers[k].iter().enumerate() {
            for (a, ca) in layers[k - 1].iter().enumerate() {
                if !best[k - 1][a].is_finite() {
                    continue;
                }
                let own_pair = a == 0 && b == 0;
                let close = (ca.q.delta - cb.q.delta).abs() <= 1.5 * cell_delta
                    && (ca.q.phi - cb.q.phi).abs() <= 1.5 * cell_phi;
                if !own_pair && !close {
                    continue;
                }
                let cost = best[k - 1][a] + objective.motion_cost(&ca.q, ca.cost, &cb.q, cb.cost);
                if cost < best[k][b] && (own_pair || validity.check_motion(&ca.q, &cb.q)) {
                    best[k][b] = cost;
                    from[k][b] = a;
                }
            }
        }
    }
    // The goal layer holds only the goal; walk back.
    let mut chosen = vec![steps[last]];
    let mut c = 0;
    for k in (1..steps.len()).rev() {
        c = from[k][c];
        chosen.push(layers[k - 1][c].q);
    }
    chosen.reverse();
    Some(chosen)
}

//! RRT* (k-nearest variant): an anytime, asymptotically optimal tree for a choice of
//! objective: configuration path length, deformation (the curvature energy integrated
//! along the path), or a weighted sum.

use rand::Rng;

use super::{NearestTree, Objective, Plan, Query, StateSpace, Termination, Validity, trace};
use crate::scene::Config;

const GOAL_BIAS: f64 = 0.05;

/// The objective's cost of the motion `a -> b` (energies `ea`, `eb` of its ends; the
/// deformation integral by the trapezoid rule over the configuration distance).
fn edge_cost(objective: Objective, d: f64, ea: f64, eb: f64) -> f64 {
    let deformation = 0.5 * (ea + eb) * d;
    match objective {
        Objective::PathLength => d,
        Objective::Deformation => deformation,
        Objective::Weighted(w) => w * d + (1.0 - w) * deformation,
    }
}

pub(super) fn solve<S: StateSpace, V: Validity>(
    query: &mut Query<S, V>,
    termination: &Termination,
) -> Plan {
    let objective = query.objective;
    let beam = query.deformation.map(|d| d.beam);
    // Curvature energy of a (valid) configuration; 0 when the objective ignores it.
    let energy = |q: &Config| match (objective, beam) {
        (Objective::PathLength, _) | (_, None) => 0.0,
        (_, Some(b)) => b
            .shape(q.delta, q.phi)
            .map_or(0.0, |s| s.curvature_energy()),
    };
    let goal_energy = energy(&query.goal);
    let mut energies = vec![energy(&query.start)];
    let mut nodes = vec![query.start];
    let mut parents = vec![0usize];
    let mut costs = vec![0.0f64];
    let mut children: Vec<Vec<usize>> = vec![Vec::new()];
    let mut nearest = NearestTree::new();
    nearest.add(query.space, &query.start, 0);
    // Nodes with a valid motion to the goal.
    let mut goal_links: Vec<usize> = Vec::new();
    let mut iteration = 0;
    loop {
        if termination.reached(iteration)
            || (termination.stops_at_first_solution() && !goal_links.is_empty())
        {
            break;
        }
        iteration += 1;
        query.observe(|o| o.iteration(iteration));
        let target = if query.rng.random_bool(GOAL_BIAS) {
            query.goal
        } else {
            query.sample()
        };
        let near = nearest.nearest(query.space, &target);
        let to = query.steer(&nodes[near], &target);
        // A zero-length extension adds nothing (and a k-d tree cannot split equal points).
        if to == nodes[near] || !query.validity.check_motion(&nodes[near], &to).valid {
            continue;
        }
        let to_energy = energy(&to);
        // k-nearest RRT*: k = 2e ln(n) neighbours keeps asymptotic optimality without a
        // radius to tune against the space's volume.
        let k = (2.0 * std::f64::consts::E * (nodes.len() as f64 + 1.0).ln()).ceil() as usize;
        let neighbours = nearest.k_nearest(query.space, &to, k);
        // Choose the parent: candidates by cost, the first with a valid motion (the nearest
        // node's motion is already known valid, so the search stops there at the latest).
        let mut candidates: Vec<(f64, usize)> = neighbours
            .iter()
            .map(|&m| {
                (
                    costs[m]
                        + edge_cost(
                            objective,
                            query.space.distance(&nodes[m], &to),
                            energies[m],
                            to_energy,
                        ),
                    m,
                )
            })
            .filter(|&(_, m)| m != near)
            .collect();
        let near_cost = costs[near]
            + edge_cost(
                objective,
                query.space.distance(&nodes[near], &to),
                energies[near],
                to_energy,
            );
        candidates.retain(|&(c, _)| c < near_cost);
        candidates.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let (mut parent, mut cost) = (near, near_cost);
        for (c, m) in candidates {
            if query.validity.check_motion(&nodes[m], &to).valid {
                (parent, cost) = (m, c);
                break;
            }
        }
        let new = nodes.len();
        nodes.push(to);
        parents.push(parent);
        costs.push(cost);
        energies.push(to_energy);
        children.push(Vec::new());
        children[parent].push(new);
        query.observe(|o| o.connected(&nodes[parent], &to));
        nearest.add(query.space, &to, new);
        for &m in &neighbours {
            let c = cost
                + edge_cost(
                    objective,
                    query.space.distance(&to, &nodes[m]),
                    to_energy,
                    energies[m],
                );
            if m != parent && c < costs[m] && query.validity.check_motion(&to, &nodes[m]).valid {
                let old = parents[m];
                children[old].retain(|&k| k != m);
                parents[m] = new;
                children[new].push(m);
                query.observe(|o| o.connected(&to, &nodes[m]));
                // Lower the whole subtree's costs by the same amount.
                let drop = costs[m] - c;
                let mut stack = vec![m];
                while let Some(k) = stack.pop() {
                    costs[k] -= drop;
                    stack.extend(children[k].iter().copied());
                }
            }
        }
        if query.space.distance(&to, &query.goal) <= query.step
            && (to == query.goal || query.validity.check_motion(&to, &query.goal).valid)
        {
            goal_links.push(new);
        }
    }
    let best = goal_links.iter().copied().min_by(|&a, &b| {
        let goal_cost = |i: usize| {
            costs[i]
                + edge_cost(
                    objective,
                    query.space.distance(&nodes[i], &query.goal),
                    energies[i],
                    goal_energy,
                )
        };
        let (ca, cb) = (goal_cost(a), goal_cost(b));
        ca.total_cmp(&cb).then(a.cmp(&b))
    });
    let path = best.map(|b| {
        let mut path = trace(&nodes, &parents, b);
        if nodes[b] != query.goal {
            path.push(query.goal);
        }
        path
    });
    Plan::from_search(path, iteration, nodes.len())
}

//! The paper's refinement (Eqs. 36-37) converging to the held elastica.
use elastica::{
    DiscreteEnds, ElasticaError, NullSpaceBeam, analytic_held, discrete_refinement, held,
};
use nalgebra::Point2;

fn seed(beam: &NullSpaceBeam, nodes: usize) -> Vec<f64> {
    let p = beam.points_by_arc_length(nodes).unwrap();
    p.windows(2)
        .map(|w| (w[1].y - w[0].y).atan2(w[1].x - w[0].x))
        .collect()
}

/// (energy error, max node distance) against the held elastica for line A of Fig. 7.
fn errors(nodes: usize, ends: DiscreteEnds) -> (f64, f64) {
    let (x, y, phi) = (0.88, 0.4, std::f64::consts::FRAC_PI_3.atan());
    let (exact, _) = held(1.0, x, y, phi, 2).unwrap();
    let beam = analytic_held(1.0, x, y, phi).unwrap();
    let c = discrete_refinement(
        1.0,
        Point2::new(x, y),
        phi,
        nodes,
        ends,
        &seed(&beam, nodes),
    )
    .unwrap();
    assert_eq!(c.nodes.len(), nodes);
    let last = c.nodes[nodes - 1];
    assert!((last - Point2::new(x, y)).norm() < 1e-12, "end {last:?}");
    let h = 1.0 / (nodes - 1) as f64;
    if ends == DiscreteEnds::Segments {
        assert_eq!(c.angles[0], 0.0);
        assert_eq!(c.angles[nodes - 2], phi);
    }
    let dist = c
        .nodes
        .iter()
        .enumerate()
        .map(|(i, p)| (p - exact.at(i as f64 * h).position).norm())
        .fold(0.0, f64::max);
    ((c.energy - exact.curvature_energy()).abs(), dist)
}

#[test]
fn node_tangents_converge_at_second_order() {
    let (e1, d1) = errors(65, DiscreteEnds::Nodes);
    let (e2, d2) = errors(129, DiscreteEnds::Nodes);
    let (re, rd) = ((e1 / e2).log2(), (d1 / d2).log2());
    assert!(
        (1.8..2.2).contains(&re) && (1.8..2.2).contains(&rd),
        "rates {re} {rd}"
    );
    assert!(e2 < 1e-5 && d2 < 1e-5);
}

#[test]
fn paper_segments_converge_at_first_order() {
    let (e1, d1) = errors(65, DiscreteEnds::Segments);
    let (e2, d2) = errors(129, DiscreteEnds::Segments);
    let (re, rd) = ((e1 / e2).log2(), (d1 / d2).log2());
    assert!(
        (0.9..1.3).contains(&re) && (0.9..1.3).contains(&rd),
        "rates {re} {rd}"
    );
}

#[test]
fn invalid_discrete_requests() {
    let s = vec![0.0; 9];
    assert!(
        discrete_refinement(1.0, Point2::new(1.0, 0.1), 0.0, 10, DiscreteEnds::Nodes, &s).is_err()
    );
    assert!(matches!(
        discrete_refinement(
            1.0,
            Point2::new(0.5, 0.1),
            0.0,
            10,
            DiscreteEnds::Nodes,
            &s[..5]
        ),
        Err(ElasticaError::Domain { .. })
    ));
    assert!(
        discrete_refinement(
            1.0,
            Point2::new(0.5, f64::NAN),
            0.0,
            10,
            DiscreteEnds::Nodes,
            &s
        )
        .is_err()
    );
    assert!(
        discrete_refinement(
            1.0,
            Point2::new(0.5, 0.1),
            0.0,
            3,
            DiscreteEnds::Segments,
            &s[..2]
        )
        .is_err()
    );
}

//! Whether a polygon's edges meet anywhere but at their shared vertices: a sweep line
//! (Shamos and Hoey's), exact where it decides, `O(n log n)` for every input.

use std::cmp::Ordering;

use crate::geometry::Point;

/// A pair of edges of the polygon `v` that meet, `i < j` (edge `k` runs from vertex `k`
/// to vertex `k + 1`, cyclically), or `None` when it is simple. Non-adjacent edges meet
/// when the closed segments share a point; adjacent ones when they fold back along each
/// other (collinear, and overlapping beyond their shared vertex). Wants at least 3
/// vertices, no two consecutive ones equal.
///
/// The method (Shamos and Hoey's sweep): a line sweeps the plane in the lexicographic
/// order of the points (by x, then by y: a line turned a hair counter-clockwise from
/// vertical, so that vertical edges and shared x coordinates need no case of their own),
/// stopping at each vertex. The edges it crosses are kept in their bottom-to-top order
/// in a balanced tree (an AVL tree indexed by rank). A point that is two vertices is a
/// meeting, found by the sort. At a vertex, a binary search finds the edges below it,
/// and the edges through it follow them: the vertex's own edges that end there, and any
/// other edge, which touches the vertex's edges there. Otherwise those that end there
/// are removed, those that start there inserted (two starting along one line fold back),
/// and each pair of edges that has just become neighbours in the order is tested. Until
/// the sweep reaches the lexicographically first point where two edges meet, the edges
/// it crosses do not cross each other, so the tree's order is one total order; if that
/// point is a vertex, the vertex finds it; if not, the two edges crossing there were
/// neighbours before it and were tested. So the sweep stops at or before that point
/// (having found it or another meeting). Which pair is reported is fixed by the
/// vertices alone.
///
/// Exactness: the only geometric question asked is the side of a line through two
/// vertices on which a third lies, answered exactly (Shewchuk's adaptive predicate, the
/// `robust` crate's `orient2d`; exact unless products of coordinate differences
/// underflow, below about `1e-154`), besides comparisons of coordinates. So the tree's
/// comparisons are consistent, and touching, collinear overlapping and coincident
/// vertices are told apart from near misses at any coordinate.
///
/// Cost: the sort, then at each vertex one search (and at most three steps on from where
/// it ends, to the edges through the vertex and the one above), at most two removals and
/// two insertions (none where one edge ends and the next starts: it takes the other's
/// place), in a tree of depth at most `1.44 log2 n`, and at most two pair tests:
/// `O(n log n)` time and `O(n)` memory whatever the polygon's shape.
pub fn intersecting_edges(v: &[Point]) -> Option<(usize, usize)> {
    Sweep::new(v).run()
}

/// [`intersecting_edges`], and how many orientation tests it made (for the test of its
/// cost).
#[cfg(test)]
pub(crate) fn intersecting_edges_counted(v: &[Point]) -> (Option<(usize, usize)>, u64) {
    let mut sweep = Sweep::new(v);
    let found = sweep.run();
    (found, sweep.orientations)
}

/// The lexicographic order of two points, with `-0.0` equal to `0.0`.
fn lexicographic(a: &Point, b: &Point) -> Ordering {
    // Adding zero turns -0.0 into 0.0; `total_cmp` is then the numeric order of finite
    // coordinates (and still a total order, should a NaN come in).
    let key = |p: &Point| (p.x + 0.0, p.y + 0.0);
    let ((ax, ay), (bx, by)) = (key(a), key(b));
    ax.total_cmp(&bx).then(ay.total_cmp(&by))
}

/// The sign of the orientation of `c` against the line from `a` to `b`: `Greater` when
/// `c` lies to its left (counter-clockwise), `Equal` when on it. Exact.
fn orientation(a: &Point, b: &Point, c: &Point) -> Ordering {
    let coord = |p: &Point| robust::Coord { x: p.x, y: p.y };
    robust::orient2d(coord(a), coord(b), coord(c))
        .partial_cmp(&0.0)
        .unwrap_or(Ordering::Equal)
}

/// `p`, known to be on the line through `a` and `b`, lies on the closed segment between
/// them (both coordinates within the segment's box: exact).
fn within_box(a: &Point, b: &Point, p: &Point) -> bool {
    p.x >= a.x.min(b.x) && p.x <= a.x.max(b.x) && p.y >= a.y.min(b.y) && p.y <= a.y.max(b.y)
}

struct Sweep<'a> {
    v: &'a [Point],
    /// Orientation tests made so far.
    orientations: u64,
}

impl<'a> Sweep<'a> {
    fn new(v: &'a [Point]) -> Self {
        Sweep { v, orientations: 0 }
    }

    fn orient(&mut self, a: &Point, b: &Point, c: &Point) -> Ordering {
        self.orientations += 1;
        orientation(a, b, c)
    }

    fn n(&self) -> usize {
        self.v.len()
    }

    /// Edge `e`'s ends, the lexicographically smaller first.
    fn ends(&self, e: usize) -> (&'a Point, &'a Point) {
        let (a, b) = (&self.v[e], &self.v[(e + 1) % self.n()]);
        if lexicographic(a, b) == Ordering::Greater {
            (b, a)
        } else {
            (a, b)
        }
    }

    /// The pair `(i, j)` of edges `a` and `b`, `i < j`.
    fn pair(a: usize, b: usize) -> (usize, usize) {
        (a.min(b), a.max(b))
    }

    /// Whether edges `a` and `b` (distinct) meet: adjacent ones fold back, others touch.
    fn meet(&mut self, a: usize, b: usize) -> bool {
        let n = self.n();
        let v = self.v;
        let (shared, p, q) = if (a + 1) % n == b {
            (&v[b], &v[a], &v[(b + 1) % n])
        } else if (b + 1) % n == a {
            (&v[a], &v[b], &v[(a + 1) % n])
        } else {
            let ((p, q), (r, s)) = (self.ends(a), self.ends(b));
            return self.touch(p, q, r, s);
        };
        // Collinear, and both far ends on the same side of the shared vertex.
        self.orient(p, shared, q) == Ordering::Equal
            && lexicographic(p, shared) == lexicographic(q, shared)
    }

    /// Whether the closed segments `pq` and `rs` share a point (exactly).
    fn touch(&mut self, p: &Point, q: &Point, r: &Point, s: &Point) -> bool {
        let apart = |lo: f64, hi: f64, a: f64, b: f64| hi < a.min(b) || lo > a.max(b);
        if apart(p.x.min(q.x), p.x.max(q.x), r.x, s.x)
            || apart(p.y.min(q.y), p.y.max(q.y), r.y, s.y)
        {
            return false;
        }
        let (d1, d2) = (self.orient(p, q, r), self.orient(p, q, s));
        let (d3, d4) = (self.orient(r, s, p), self.orient(r, s, q));
        let opposite = |x: Ordering, y: Ordering| x != Ordering::Equal && x == y.reverse();
        (opposite(d1, d2) && opposite(d3, d4))
            || (d1 == Ordering::Equal && within_box(p, q, r))
            || (d2 == Ordering::Equal && within_box(p, q, s))
            || (d3 == Ordering::Equal && within_box(r, s, p))
            || (d4 == Ordering::Equal && within_box(r, s, q))
    }

    /// Edge `e` as the tree keeps it.
    fn edge(&self, e: usize) -> Edge {
        let (left, right) = self.ends(e);
        Edge {
            id: e,
            left: *left,
            right: *right,
        }
    }

    fn run(&mut self) -> Option<(usize, usize)> {
        let v = self.v;
        let n = self.n();
        debug_assert!(n >= 3 && (0..n).all(|i| v[i] != v[(i + 1) % n]));
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_unstable_by(|&a, &b| lexicographic(&v[a], &v[b]).then(a.cmp(&b)));
        // A point that is two vertices: the edges leaving them touch there (they are not
        // adjacent, as consecutive vertices differ).
        if let Some(w) = order
            .windows(2)
            .find(|w| lexicographic(&v[w[0]], &v[w[1]]) == Ordering::Equal)
        {
            return Some(Self::pair(w[0], w[1]));
        }
        let filler = Edge {
            id: usize::MAX,
            left: Point::origin(),
            right: Point::origin(),
        };
        let mut status = RankTree::with_capacity(n, filler);
        let mut path = Vec::new();
        for &i in &order {
            let p = &v[i];
            let (before, after) = ((i + n - 1) % n, i);
            // The edges the sweep crosses below p are the first `lo`; those through p
            // follow: the vertex's own that end here (any other is a meeting), then the
            // edge above.
            let (lo, below) = status.search(
                |e| self.orient(&e.left, &e.right, p) == Ordering::Greater,
                &mut path,
            );
            let mut ending = [EMPTY; 2];
            let mut ends = 0;
            let mut above = None;
            while let Some(t) = status.next(&mut path) {
                let e = status.value(t);
                if self.orient(&e.left, &e.right, p) != Ordering::Equal {
                    above = Some(e.id);
                    break;
                }
                if e.id != before && e.id != after {
                    // `e` passes through vertex i: it touches edge i, unless it is edge
                    // i + 1, along which edge i then folds back.
                    return Some(Self::pair(e.id, i));
                }
                ending[ends] = t;
                ends += 1;
            }
            // Those that start here, in their order.
            let far = |e: usize| {
                if e == before {
                    &v[before]
                } else {
                    &v[(i + 1) % n]
                }
            };
            let mut starting = [before, after];
            let mut starts = 0;
            for e in [before, after] {
                if lexicographic(far(e), p) == Ordering::Greater {
                    starting[starts] = e;
                    starts += 1;
                }
            }
            let starting = &mut starting[..starts];
            if let [a, b] = *starting {
                match self.orient(p, far(a), far(b)) {
                    // Collinear, both to the right of p: they fold back.
                    Ordering::Equal => return Some(Self::pair(a, b)),
                    // b turns clockwise from a: b is below.
                    Ordering::Less => starting.swap(0, 1),
                    Ordering::Greater => {}
                }
            }
            if ends == 1 && starts == 1 {
                // The edge going on from here takes the place of the one ending here.
                status.set(ending[0], self.edge(starting[0]));
            } else {
                for _ in 0..ends {
                    status.remove(lo);
                }
                for (k, &e) in starting.iter().enumerate() {
                    status.insert(lo + k, self.edge(e));
                }
            }
            // The pairs that have just become neighbours.
            let below = below.map(|e| e.id);
            let lowest = starting.first().copied().or(above);
            let highest = starting.last().copied().or(below);
            for (a, b) in [(below, lowest), (highest, above)] {
                if let (Some(a), Some(b)) = (a, b)
                    && a != b
                    && self.meet(a, b)
                {
                    return Some(Self::pair(a, b));
                }
                if starting.is_empty() {
                    // Below and above are the one new pair.
                    break;
                }
            }
        }
        None
    }
}

/// An edge as the sweep's tree keeps it: its index and its ends, the lexicographically
/// smaller first (beside the links the searches follow).
#[derive(Clone, Copy)]
struct Edge {
    id: usize,
    left: Point,
    right: Point,
}

/// A sequence of values in a balanced binary tree (AVL) indexed by rank: inserting and
/// removing at a rank, and finding where a predicate that holds on a prefix stops
/// holding, each in `O(log n)`, then walking on from there. Nodes live in one vector;
/// index 0 is the empty tree.
struct RankTree<T> {
    nodes: Vec<Node<T>>,
    root: u32,
    /// Nodes removed, for reuse.
    free: Vec<u32>,
}

#[derive(Clone, Copy)]
struct Node<T> {
    value: T,
    left: u32,
    right: u32,
    height: u8,
    size: u32,
}

const EMPTY: u32 = 0;

impl<T: Copy> RankTree<T> {
    /// An empty tree with room for `capacity` values; `filler` is never returned.
    fn with_capacity(capacity: usize, filler: T) -> Self {
        let mut nodes = Vec::with_capacity(capacity + 1);
        nodes.push(Node {
            value: filler,
            left: EMPTY,
            right: EMPTY,
            height: 0,
            size: 0,
        });
        RankTree {
            nodes,
            root: EMPTY,
            free: Vec::new(),
        }
    }

    #[cfg(test)]
    fn len(&self) -> usize {
        self.nodes[self.root as usize].size as usize
    }

    fn node(&self, t: u32) -> &Node<T> {
        &self.nodes[t as usize]
    }

    /// The value at `rank` (below [`RankTree::len`]).
    #[cfg(test)]
    fn get(&self, mut rank: usize) -> T {
        let mut t = self.root;
        loop {
            let node = self.node(t);
            let left = self.node(node.left).size as usize;
            match rank.cmp(&left) {
                Ordering::Less => t = node.left,
                Ordering::Equal => return node.value,
                Ordering::Greater => {
                    rank -= left + 1;
                    t = node.right;
                }
            }
        }
    }

    /// How many values from the first on satisfy `holds`, which holds on a prefix, and
    /// the last of them. Leaves in `path` a cursor on the first value that does not
    /// hold, for [`RankTree::next`].
    fn search(&self, mut holds: impl FnMut(&T) -> bool, path: &mut Vec<u32>) -> (usize, Option<T>) {
        path.clear();
        let (mut t, mut count, mut last) = (self.root, 0, None);
        while t != EMPTY {
            let node = self.node(t);
            if holds(&node.value) {
                count += self.node(node.left).size as usize + 1;
                last = Some(node.value);
                t = node.right;
            } else {
                // Its left subtree, then itself, come next.
                path.push(t);
                t = node.left;
            }
        }
        (count, last)
    }

    /// The node at the cursor `path`, which moves on to the next (`O(log n)` at worst).
    fn next(&self, path: &mut Vec<u32>) -> Option<u32> {
        let t = path.pop()?;
        let mut s = self.node(t).right;
        while s != EMPTY {
            path.push(s);
            s = self.node(s).left;
        }
        Some(t)
    }

    fn value(&self, t: u32) -> T {
        self.node(t).value
    }

    /// Replaces node `t`'s value (in the same place of the sequence).
    fn set(&mut self, t: u32, value: T) {
        self.nodes[t as usize].value = value;
    }

    /// Inserts `value` so that it is at `rank` (at most [`RankTree::len`]).
    fn insert(&mut self, rank: usize, value: T) {
        let node = Node {
            value,
            left: EMPTY,
            right: EMPTY,
            height: 1,
            size: 1,
        };
        let new = match self.free.pop() {
            Some(t) => {
                self.nodes[t as usize] = node;
                t
            }
            None => {
                self.nodes.push(node);
                u32::try_from(self.nodes.len() - 1).expect("fewer than 2^32 edges")
            }
        };
        self.root = self.insert_at(self.root, rank, new);
    }

    fn insert_at(&mut self, t: u32, rank: usize, new: u32) -> u32 {
        if t == EMPTY {
            return new;
        }
        let node = *self.node(t);
        let left = self.node(node.left).size as usize;
        if rank <= left {
            let l = self.insert_at(node.left, rank, new);
            self.nodes[t as usize].left = l;
        } else {
            let r = self.insert_at(node.right, rank - left - 1, new);
            self.nodes[t as usize].right = r;
        }
        self.rebalance(t)
    }

    /// Removes the value at `rank` (below [`RankTree::len`]).
    fn remove(&mut self, rank: usize) {
        self.root = self.remove_at(self.root, rank);
    }

    fn remove_at(&mut self, t: u32, rank: usize) -> u32 {
        let node = *self.node(t);
        let left = self.node(node.left).size as usize;
        match rank.cmp(&left) {
            Ordering::Less => {
                let l = self.remove_at(node.left, rank);
                self.nodes[t as usize].left = l;
            }
            Ordering::Greater => {
                let r = self.remove_at(node.right, rank - left - 1);
                self.nodes[t as usize].right = r;
            }
            Ordering::Equal => {
                if node.left == EMPTY || node.right == EMPTY {
                    self.free.push(t);
                    return node.left.max(node.right);
                }
                // Take the successor's value, and remove the successor.
                let mut s = node.right;
                while self.node(s).left != EMPTY {
                    s = self.node(s).left;
                }
                self.nodes[t as usize].value = self.node(s).value;
                let r = self.remove_at(node.right, 0);
                self.nodes[t as usize].right = r;
            }
        }
        self.rebalance(t)
    }

    /// Updates `t`'s height and size from its children, and rotates it if they differ
    /// in height by 2; returns the subtree's new root.
    fn rebalance(&mut self, t: u32) -> u32 {
        self.update(t);
        let node = *self.node(t);
        let (lh, rh) = (self.node(node.left).height, self.node(node.right).height);
        if lh > rh + 1 {
            let l = *self.node(node.left);
            if self.node(l.left).height < self.node(l.right).height {
                let ll = self.rotate_left(node.left);
                self.nodes[t as usize].left = ll;
            }
            self.rotate_right(t)
        } else if rh > lh + 1 {
            let r = *self.node(node.right);
            if self.node(r.right).height < self.node(r.left).height {
                let rr = self.rotate_right(node.right);
                self.nodes[t as usize].right = rr;
            }
            self.rotate_left(t)
        } else {
            t
        }
    }

    fn update(&mut self, t: u32) {
        let node = *self.node(t);
        let (l, r) = (*self.node(node.left), *self.node(node.right));
        let n = &mut self.nodes[t as usize];
        n.height = l.height.max(r.height) + 1;
        n.size = l.size + r.size + 1;
    }

    fn rotate_right(&mut self, t: u32) -> u32 {
        let l = self.node(t).left;
        self.nodes[t as usize].left = self.node(l).right;
        self.nodes[l as usize].right = t;
        self.update(t);
        self.update(l);
        l
    }

    fn rotate_left(&mut self, t: u32) -> u32 {
        let r = self.node(t).right;
        self.nodes[t as usize].right = self.node(r).left;
        self.nodes[r as usize].left = t;
        self.update(t);
        self.update(r);
        r
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{cross, segments_touch};
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;
    use std::f64::consts::TAU;

    fn polygon(points: &[(f64, f64)]) -> Vec<Point> {
        points.iter().map(|&(x, y)| Point::new(x, y)).collect()
    }

    /// The polygon without consecutive repeats (cyclically): the sweep's precondition.
    fn without_repeats(mut v: Vec<Point>) -> Vec<Point> {
        v.dedup();
        while v.len() > 1 && v[0] == v[v.len() - 1] {
            v.pop();
        }
        v
    }

    /// Whether edges `i < j` meet, as the quadratic check did (exact at the small integer
    /// coordinates these tests use it on).
    fn reference_meets(v: &[Point], i: usize, j: usize) -> bool {
        let n = v.len();
        let edge = |k: usize| (&v[k], &v[(k + 1) % n]);
        let ((a, b), (c, d)) = (edge(i), edge(j));
        if j == i + 1 {
            cross(a - b, d - b) == 0.0 && (a - b).dot(&(d - b)) > 0.0
        } else if i == 0 && j == n - 1 {
            cross(b - a, c - a) == 0.0 && (b - a).dot(&(c - a)) > 0.0
        } else {
            segments_touch(a, b, c, d)
        }
    }

    /// Every pair of edges that meet: the brute-force `O(n^2)` reference.
    fn reference(v: &[Point]) -> Vec<(usize, usize)> {
        let n = v.len();
        (0..n)
            .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
            .filter(|&(i, j)| reference_meets(v, i, j))
            .collect()
    }

    #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
    enum Kind {
        /// Adjacent edges folding back along each other.
        FoldBack,
        /// Non-adjacent edges along one line, sharing more than a point.
        CollinearOverlap,
        /// A vertex on another edge (or on another vertex).
        Touching,
        /// Crossing at a point interior to both.
        Crossing,
    }

    fn kind(v: &[Point], i: usize, j: usize) -> Kind {
        let n = v.len();
        if j == i + 1 || (i == 0 && j == n - 1) {
            return Kind::FoldBack;
        }
        let edge = |k: usize| (v[k], v[(k + 1) % n]);
        let ((a, b), (c, d)) = (edge(i), edge(j));
        let sides = [
            cross(b - a, c - a),
            cross(b - a, d - a),
            cross(d - c, a - c),
            cross(d - c, b - c),
        ];
        if sides.iter().all(|&s| s == 0.0) {
            // Collinear: more than a point in common when the projections overlap.
            let axis = usize::from(a.x == b.x);
            let (lo1, hi1) = (a[axis].min(b[axis]), a[axis].max(b[axis]));
            let (lo2, hi2) = (c[axis].min(d[axis]), c[axis].max(d[axis]));
            if lo1.max(lo2) < hi1.min(hi2) {
                return Kind::CollinearOverlap;
            }
            return Kind::Touching;
        }
        if sides.contains(&0.0) {
            Kind::Touching
        } else {
            Kind::Crossing
        }
    }

    /// The sweep's answer agrees with the reference: `None` exactly when no pair meets,
    /// else a pair that does, `i < j`. Returns the reported pair's kind.
    fn assert_agrees(v: &[Point]) -> Option<Kind> {
        let truth = reference(v);
        let got = intersecting_edges(v);
        assert_eq!(got, intersecting_edges(v), "deterministic: {v:?}");
        match got {
            None => {
                assert!(truth.is_empty(), "missed {truth:?} in {v:?}");
                None
            }
            Some((i, j)) => {
                assert!(i < j && j < v.len(), "({i}, {j}) in {v:?}");
                assert!(
                    truth.contains(&(i, j)),
                    "({i}, {j}) do not meet; {truth:?} do, in {v:?}"
                );
                Some(kind(v, i, j))
            }
        }
    }

    /// A star-shaped polygon of `n` vertices at distinct random angles and random radii
    /// up to `r`, rounded to integers (which may make it not simple).
    fn star(rng: &mut ChaCha8Rng, n: usize, r: f64) -> Vec<Point> {
        let mut angles: Vec<f64> = (0..n).map(|_| rng.random_range(0.0..TAU)).collect();
        angles.sort_by(f64::total_cmp);
        let v = angles
            .iter()
            .map(|a| {
                let radius = rng.random_range(0.1 * r..=r);
                Point::new((radius * a.cos()).round(), (radius * a.sin()).round())
            })
            .collect();
        without_repeats(v)
    }

    /// `n` random points of a small grid, in random order.
    fn scramble(rng: &mut ChaCha8Rng, n: usize, grid: i32) -> Vec<Point> {
        let v = (0..n)
            .map(|_| {
                Point::new(
                    f64::from(rng.random_range(0..grid)),
                    f64::from(rng.random_range(0..grid)),
                )
            })
            .collect();
        without_repeats(v)
    }

    /// A histogram of bars of random heights 0 to 3 on a base (a zero bar lies along the
    /// base: a collinear overlap), turned by a random quarter turn.
    fn histogram(rng: &mut ChaCha8Rng) -> Vec<Point> {
        let bars = rng.random_range(2..12);
        let mut v = vec![Point::new(0.0, 0.0)];
        for k in 0..bars {
            let h = f64::from(rng.random_range(if k == 0 || k + 1 == bars { 1 } else { 0 }..4));
            v.push(Point::new(k as f64, h));
            v.push(Point::new(k as f64 + 1.0, h));
        }
        v.push(Point::new(bars as f64, 0.0));
        let turns = rng.random_range(0..4);
        for p in &mut v {
            for _ in 0..turns {
                *p = Point::new(-p.y, p.x);
            }
        }
        without_repeats(v)
    }

    fn gcd(a: i64, b: i64) -> i64 {
        if b == 0 { a.abs() } else { gcd(b, a % b) }
    }

    /// A grid point of the segment `ab` (integer ends), chosen at random.
    fn grid_point_on(rng: &mut ChaCha8Rng, a: &Point, b: &Point) -> Point {
        let (dx, dy) = ((b.x - a.x) as i64, (b.y - a.y) as i64);
        let g = gcd(dx, dy).max(1);
        let s = rng.random_range(0..=g) as f64;
        Point::new(a.x + s * (dx / g) as f64, a.y + s * (dy / g) as f64)
    }

    /// A simple polygon with one vertex moved: to a random point of its box (a crossing,
    /// often), onto a non-adjacent edge (touching), or onto the ray of its next edge (its
    /// edge folds back along that one).
    fn moved(rng: &mut ChaCha8Rng) -> Vec<Point> {
        let mut v = loop {
            let n = rng.random_range(5..60);
            let v = star(rng, n, 1000.0);
            if v.len() >= 5 && reference(&v).is_empty() {
                break v;
            }
        };
        let n = v.len();
        let k = rng.random_range(0..n);
        v[k] = match rng.random_range(0..3) {
            0 => Point::new(
                rng.random_range(-1000.0f64..1000.0).round(),
                rng.random_range(-1000.0f64..1000.0).round(),
            ),
            1 => {
                // Edge j is not incident to vertex k.
                let j = (k + rng.random_range(1..n - 1)) % n;
                grid_point_on(rng, &v[j], &v[(j + 1) % n])
            }
            _ => {
                let (a, b) = (v[(k + 1) % n], v[(k + 2) % n]);
                let p = grid_point_on(rng, &a, &b);
                // Beyond the next edge's far end, sometimes.
                if rng.random_bool(0.3) { p + (b - a) } else { p }
            }
        };
        without_repeats(v)
    }

    #[test]
    fn the_sweep_agrees_with_brute_force_on_random_polygons() {
        let mut rng = ChaCha8Rng::seed_from_u64(25);
        let mut simple = 0;
        let mut kinds = std::collections::BTreeMap::new();
        for case in 0..6000 {
            let v = match case % 6 {
                0 => {
                    let n = rng.random_range(3..300);
                    star(&mut rng, n, 1e6)
                }
                1 => {
                    let n = rng.random_range(3..40);
                    let r = [4.0, 10.0, 30.0][rng.random_range(0..3)];
                    star(&mut rng, n, r)
                }
                2 => {
                    let n = rng.random_range(3..14);
                    let grid = rng.random_range(2..7);
                    scramble(&mut rng, n, grid)
                }
                3 => histogram(&mut rng),
                _ => moved(&mut rng),
            };
            if v.len() < 3 {
                continue;
            }
            match assert_agrees(&v) {
                None => simple += 1,
                Some(k) => *kinds.entry(k).or_insert(0) += 1,
            }
        }
        // Every case the sweep has to tell apart came up, many times.
        assert!(simple > 1000, "{simple} simple");
        for k in [
            Kind::FoldBack,
            Kind::CollinearOverlap,
            Kind::Touching,
            Kind::Crossing,
        ] {
            assert!(kinds.get(&k).copied().unwrap_or(0) >= 50, "{kinds:?}");
        }
    }

    #[test]
    fn degenerate_polygons_are_told_apart() {
        let simple = [
            // A square; a comb of vertical edges sharing x coordinates.
            polygon(&[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]),
            polygon(&[
                (0.0, 0.0),
                (5.0, 0.0),
                (5.0, 3.0),
                (4.0, 3.0),
                (4.0, 1.0),
                (3.0, 1.0),
                (3.0, 3.0),
                (2.0, 3.0),
                (2.0, 1.0),
                (1.0, 1.0),
                (1.0, 3.0),
                (0.0, 3.0),
            ]),
            // Collinear consecutive edges going on straight (not folding back), also
            // across vertex 0.
            polygon(&[
                (0.0, 0.0),
                (1.0, 0.0),
                (2.0, 0.0),
                (2.0, 2.0),
                (2.0, 3.0),
                (0.0, 3.0),
            ]),
            polygon(&[(1.0, 0.0), (4.0, 0.0), (4.0, 4.0), (0.0, 4.0), (0.0, 0.0)]),
            // A vertex close to a non-adjacent edge without touching it.
            polygon(&[
                (0.0, 0.0),
                (4.0, 0.0),
                (4.0, 4.0),
                (2.0, 1e-300),
                (0.0, 4.0),
            ]),
        ];
        for v in &simple {
            assert_eq!(intersecting_edges(v), None, "{v:?}");
            assert_eq!(assert_agrees(v), None);
        }
        let not_simple = [
            // A bow tie: the one crossing.
            (
                polygon(&[(0.0, 0.0), (2.0, 2.0), (2.0, 0.0), (0.0, 1.0)]),
                Some((0, 2)),
            ),
            // A vertex on a non-adjacent edge.
            (
                polygon(&[(0.0, 0.0), (4.0, 0.0), (4.0, 4.0), (2.0, 0.0), (0.0, 4.0)]),
                None,
            ),
            // An edge along a non-adjacent one (horizontal, then vertical).
            (
                polygon(&[
                    (0.0, 0.0),
                    (6.0, 0.0),
                    (6.0, 2.0),
                    (5.0, 2.0),
                    (5.0, 0.0),
                    (3.0, 0.0),
                    (3.0, 2.0),
                    (0.0, 2.0),
                ]),
                None,
            ),
            (
                polygon(&[
                    (0.0, 0.0),
                    (0.0, 6.0),
                    (2.0, 6.0),
                    (2.0, 5.0),
                    (0.0, 5.0),
                    (0.0, 3.0),
                    (2.0, 3.0),
                    (2.0, 0.0),
                ]),
                None,
            ),
            // Adjacent edges folding back: a vertical spike back down its own edge...
            (
                polygon(&[(0.0, 0.0), (4.0, 0.0), (4.0, 3.0), (4.0, 1.0), (0.0, 3.0)]),
                None,
            ),
            // ... and across vertex 0 (edges n - 1 and 0; the shorter one's far end is
            // on the longer, so the pairs are not pinned).
            (
                polygon(&[(1.0, 0.0), (4.0, 0.0), (4.0, 4.0), (0.0, 4.0), (2.0, 0.0)]),
                None,
            ),
            // A vertex repeated (a pinch).
            (
                polygon(&[
                    (0.0, 0.0),
                    (2.0, 0.0),
                    (1.0, 1.0),
                    (2.0, 2.0),
                    (0.0, 2.0),
                    (1.0, 1.0),
                ]),
                Some((2, 5)),
            ),
            // Many edges through one point: diameters of a star.
            (
                polygon(&[
                    (3.0, 0.0),
                    (-3.0, 0.0),
                    (3.0, 1.0),
                    (-3.0, -1.0),
                    (3.0, 3.0),
                    (-3.0, -3.0),
                    (1.0, 3.0),
                    (-1.0, -3.0),
                    (0.0, 3.0),
                    (0.0, -3.0),
                ]),
                None,
            ),
            // A vertical edge through a vertex, and a vertex on a vertical edge.
            (
                polygon(&[
                    (0.0, 0.0),
                    (2.0, 0.0),
                    (2.0, 4.0),
                    (1.0, 2.0),
                    (2.0, 2.0),
                    (0.0, 4.0),
                ]),
                None,
            ),
        ];
        for (v, pinned) in &not_simple {
            assert!(assert_agrees(v).is_some(), "{v:?}");
            if let Some(pair) = pinned {
                assert_eq!(intersecting_edges(v), Some(*pair), "{v:?}");
            }
        }
    }

    /// Coordinates near 1e9 on the grid of their ulp (2^-23): exactly `m * 2^-23`.
    const UNIT: f64 = 1.0 / 8_388_608.0;

    fn at(m: (i64, i64)) -> Point {
        Point::new(m.0 as f64 * UNIT, m.1 as f64 * UNIT)
    }

    /// The exact orientation of grid points (integers of at most 2^53: products fit).
    fn exact_orientation(a: (i64, i64), b: (i64, i64), c: (i64, i64)) -> Ordering {
        let d = |p: (i64, i64), q: (i64, i64)| (i128::from(q.0 - p.0), i128::from(q.1 - p.1));
        let ((ux, uy), (wx, wy)) = (d(a, b), d(a, c));
        (ux * wy - uy * wx).cmp(&0)
    }

    /// `(s, t)` with `s a + t b = gcd(a, b)`.
    fn bezout(a: i64, b: i64) -> (i64, i64, i64) {
        if b == 0 {
            (a, 1, 0)
        } else {
            let (g, s, t) = bezout(b, a % b);
            (g, t, s - (a / b) * t)
        }
    }

    /// A direction `u` of about 2^44 grid steps and a vector `w` with `u x w = 1`: points
    /// `p + w` are as near the line through `p` along `u` as grid points can be.
    fn near_line(rng: &mut ChaCha8Rng) -> ((i64, i64), (i64, i64)) {
        loop {
            let u = (
                rng.random_range(1i64 << 43..1 << 44),
                rng.random_range(-(1i64 << 43)..1 << 43),
            );
            let (g, s, t) = bezout(u.0, u.1);
            if g == 1 {
                // s ux + t uy = 1, so u x (-t, s) = ux s + uy t = 1.
                return (u, (-t, s));
            }
        }
    }

    #[test]
    fn orientations_are_exact_at_large_coordinates() {
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        let mut float_wrong = 0;
        for _ in 0..2000 {
            let (u, w) = near_line(&mut rng);
            let a = (
                rng.random_range(-(8i64 << 50)..7 << 50),
                rng.random_range(-(8i64 << 50)..7 << 50),
            );
            let k = rng.random_range(-3i64..=3);
            let b = (a.0 + 4 * u.0, a.1 + 4 * u.1);
            let c = (a.0 + 2 * u.0 + k * w.0, a.1 + 2 * u.1 + k * w.1);
            let expected = exact_orientation(a, b, c);
            assert_eq!(expected, k.cmp(&0));
            let (pa, pb, pc) = (at(a), at(b), at(c));
            assert_eq!(orientation(&pa, &pb, &pc), expected);
            assert_eq!(orientation(&pb, &pc, &pa), expected);
            assert_eq!(orientation(&pa, &pc, &pb), expected.reverse());
            float_wrong += usize::from(cross(pb - pa, pc - pa).partial_cmp(&0.0) != Some(expected));
        }
        // Rounded products get many of these wrong: the test tells exact from not.
        assert!(float_wrong > 100, "{float_wrong}");
    }

    /// A vertex `p` a grid step above, on, or a grid step below a long edge far from the
    /// origin: simple, touching, crossing, whatever rounding would say.
    #[test]
    fn a_vertex_a_hair_from_an_edge_is_told_apart_at_large_coordinates() {
        let mut rng = ChaCha8Rng::seed_from_u64(10);
        for _ in 0..500 {
            let (u, w) = near_line(&mut rng);
            let a = (
                rng.random_range(-(8i64 << 50)..7 << 50),
                rng.random_range(-(8i64 << 50)..7 << 50),
            );
            let b = (a.0 + 4 * u.0, a.1 + 4 * u.1);
            let up = 1i64 << 46;
            for k in [-1i64, 0, 1] {
                let p = (a.0 + 2 * u.0 + k * w.0, a.1 + 2 * u.1 + k * w.1);
                // A, B, B above, P, A above: P hangs from the roof toward the edge AB.
                let v: Vec<Point> = [a, b, (b.0, b.1 + up), p, (a.0, a.1 + up)]
                    .into_iter()
                    .map(at)
                    .collect();
                let got = intersecting_edges(&v);
                if k > 0 {
                    assert_eq!(got, None, "{v:?}");
                    assert_eq!(super::super::check_simple_polygon(&v), Ok(()));
                } else {
                    assert!(matches!(got, Some((0, 2 | 3))), "{got:?} {v:?}");
                }
            }
        }
    }

    /// Issue 25: a star whose spikes (radius 0.8 to 1.1) are long edges at every angle
    /// took quadratic time (edges paired when their boxes overlapped: 10 000 to 30 000
    /// vertices multiplied the time by 7.7, 300 000 took minutes). The sweep's work is
    /// counted, not timed: its orientation tests stay below `2 n log2 n`.
    #[test]
    fn a_zigzag_star_polygon_is_checked_in_n_log_n() {
        let n = 100_000;
        let v: Vec<Point> = (0..n)
            .map(|i| {
                let a = TAU * i as f64 / n as f64;
                let r = if i % 2 == 0 { 0.8 } else { 1.1 };
                Point::new(r * a.cos(), r * a.sin())
            })
            .collect();
        let (found, orientations) = intersecting_edges_counted(&v);
        assert_eq!(found, None);
        let bound = 2.0 * n as f64 * (n as f64).log2();
        assert!(
            (orientations as f64) < bound,
            "{orientations} orientation tests for {n} vertices (bound {bound})"
        );
        // One spike bent across its neighbour is found, at the same cost.
        let mut bent = v.clone();
        bent[n / 3] = Point::new(
            1.1 * (TAU * (n / 3 + 2) as f64 / n as f64).cos(),
            1.1 * (TAU * (n / 3 + 2) as f64 / n as f64).sin(),
        );
        let (found, orientations) = intersecting_edges_counted(&bent);
        let (i, j) = found.expect("the bent spike crosses its neighbours");
        assert!(reference_meets(&bent, i, j), "({i}, {j})");
        assert!((orientations as f64) < bound);
    }

    /// The tree against a vector doing the same insertions and removals at random ranks,
    /// with its depth within the AVL bound.
    #[test]
    fn the_rank_tree_is_a_balanced_sequence() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let mut tree = RankTree::with_capacity(16, usize::MAX);
        let mut model: Vec<usize> = Vec::new();
        for step in 0..200_000 {
            // Grow for a while, then shrink, then grow again.
            let grow = (step / 50_000) % 2 == 0;
            if model.is_empty() || rng.random_bool(if grow { 0.7 } else { 0.3 }) {
                let rank = rng.random_range(0..=model.len());
                tree.insert(rank, step);
                model.insert(rank, step);
            } else {
                let rank = rng.random_range(0..model.len());
                tree.remove(rank);
                model.remove(rank);
            }
            assert_eq!(tree.len(), model.len());
            if step % 997 == 0 {
                assert!((0..model.len()).all(|r| tree.get(r) == model[r]));
                let depth = f64::from(tree.node(tree.root).height);
                assert!(depth <= 1.45 * ((model.len() + 2) as f64).log2(), "{depth}");
                // A predicate true on a prefix: values below a threshold, in a sorted copy.
                let cut = rng.random_range(0..=model.len());
                let prefix = |r: &usize| model[..cut].contains(r);
                let mut path = Vec::new();
                let (count, last) = tree.search(prefix, &mut path);
                assert_eq!(count, cut);
                assert_eq!(last, cut.checked_sub(1).map(|r| model[r]));
                // The cursor walks on from there.
                let rest: Vec<usize> =
                    std::iter::from_fn(|| tree.next(&mut path).map(|t| tree.value(t))).collect();
                assert_eq!(rest, model[cut..]);
            }
        }
    }
}

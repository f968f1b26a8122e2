use super::*;
use crate::Vector;

/// xorshift64* generator: deterministic, no external crate.
struct Rng(u64);

impl Rng {
    fn new(seed: u64) -> Self {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }

    /// Uniform in [0, 1).
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }

    fn cloud<const D: usize>(&mut self, n: usize, lo: [f64; D], hi: [f64; D]) -> Vec<Vector<D>> {
        (0..n)
            .map(|_| Vector::<D>::from_fn(|k, _| lo[k] + (hi[k] - lo[k]) * self.next()))
            .collect()
    }
}

fn check<const D: usize>(
    queries: &[Vector<D>],
    sources: &[Vector<D>],
    radius: f64,
    periodic: &Periodicity<D>,
) -> NeighborList {
    let fast = build(queries, sources, radius, periodic);
    let slow = brute_force(queries, sources, radius, periodic);
    assert_eq!(fast.len(), queries.len());
    for (i, q) in queries.iter().enumerate() {
        assert_eq!(fast.of(i), slow.of(i), "query {i} at {q:?}");
    }
    assert_eq!(fast, slow);
    fast
}

/// Integer offsets with |offset|² <= m², i.e. lattice neighbours within m spacings.
fn lattice_count(dim: u32, m: i64) -> usize {
    let r = -m..=m;
    match dim {
        2 => r
            .clone()
            .flat_map(|i| r.clone().map(move |j| i * i + j * j))
            .filter(|&s| s <= m * m)
            .count(),
        _ => r
            .clone()
            .flat_map(|i| {
                let r = r.clone();
                r.clone()
                    .flat_map(move |j| r.clone().map(move |k| i * i + j * j + k * k))
            })
            .filter(|&s| s <= m * m)
            .count(),
    }
}

#[test]
fn random_2d_matches_brute_force() {
    let mut rng = Rng::new(1);
    let sources = rng.cloud::<2>(1500, [0.0, 0.0], [1.0, 1.0]);
    let queries = rng.cloud::<2>(1200, [-0.1, -0.1], [1.1, 1.1]);
    let l = check(&queries, &sources, 0.05, &Periodicity::none());
    assert!(l.total_pairs() > 5 * queries.len());
    let own = check(&sources, &sources, 0.05, &Periodicity::none());
    for i in 0..sources.len() {
        assert!(own.of(i).contains(&(i as u32)), "self missing for {i}");
        assert!(own.of(i).windows(2).all(|w| w[0] < w[1]));
    }
}

#[test]
fn random_3d_matches_brute_force() {
    let mut rng = Rng::new(2);
    let sources = rng.cloud::<3>(3000, [0.0; 3], [1.0, 0.5, 2.0]);
    let queries = rng.cloud::<3>(2000, [-0.2; 3], [1.2, 0.7, 2.2]);
    check(&queries, &sources, 0.1, &Periodicity::none());
    check(&sources, &sources, 0.13, &Periodicity::none());
    // A radius comparable to the whole cloud: few cells.
    check(&queries[..300], &sources, 0.9, &Periodicity::none());
}

#[test]
fn exact_support_radius_is_included_2d() {
    let d = 0.25;
    let lattice: Vec<Vector<2>> = (0..12)
        .flat_map(|i| (0..12).map(move |j| Vector::<2>::new(i as f64 * d, 0.5 + j as f64 * d)))
        .collect();
    for m in [2i64, 3] {
        let radius = m as f64 * d;
        let l = check(&lattice, &lattice, radius, &Periodicity::none());
        let centre = 6 * 12 + 6;
        assert_eq!(l.of(centre).len(), lattice_count(2, m));
        let right = ((6 + m) * 12 + 6) as u32;
        let up = (6 * 12 + 6 + m) as u32;
        assert!(l.of(centre).contains(&right) && l.of(centre).contains(&up));
    }
}

#[test]
fn exact_support_radius_is_included_3d() {
    let d = 0.25;
    let n = 9usize;
    let lattice: Vec<Vector<3>> = (0..n * n * n)
        .map(|i| {
            let (a, b, c) = (i / (n * n), (i / n) % n, i % n);
            Vector::<3>::new(a as f64 * d - 1.0, b as f64 * d, c as f64 * d + 2.0)
        })
        .collect();
    for m in [2i64, 3] {
        let radius = m as f64 * d;
        let l = check(&lattice, &lattice, radius, &Periodicity::none());
        let centre = 4 * n * n + 4 * n + 4;
        assert_eq!(l.of(centre).len(), lattice_count(3, m));
        let far = (centre + m as usize * n * n) as u32;
        assert!(l.of(centre).contains(&far));
    }
}

#[test]
fn coincident_points_are_all_listed() {
    let p = Vector::<2>::new(0.25, 0.5);
    let sources = vec![p, p, Vector::<2>::new(0.25, 0.75), p];
    let l = check(&[p], &sources, 0.25, &Periodicity::none());
    assert_eq!(l.of(0), &[0, 1, 2, 3]);
    let l = check(&[p], &[p], 1e-3, &Periodicity::none());
    assert_eq!(l.of(0), &[0]);
}

#[test]
fn periodic_x_in_2d() {
    let per = Periodicity::<2>::none().with_axis(0, 0.0, 1.0);
    let mut rng = Rng::new(3);
    let sources = rng.cloud::<2>(1500, [0.0, 0.0], [1.0, 0.6]);
    let queries = rng.cloud::<2>(800, [0.0, -0.1], [1.0, 0.7]);
    check(&queries, &sources, 0.07, &per);
    check(&sources, &sources, 0.07, &per);
    // A pair across the seam.
    let a = Vector::<2>::new(0.02, 0.3);
    let b = Vector::<2>::new(0.97, 0.3);
    let l = check(&[a], &[b], 0.05 + 1e-12, &per);
    assert_eq!(l.of(0), &[0]);
    // Unwrapped coordinates (several periods away) are the same points.
    let shifted: Vec<Vector<2>> = sources
        .iter()
        .enumerate()
        .map(|(i, s)| s + Vector::<2>::new((i % 7) as f64 - 3.0, 0.0))
        .collect();
    check(&queries, &shifted, 0.07, &per);
}

#[test]
fn periodic_xy_in_3d_with_short_periods() {
    let radius = 0.2;
    let mut rng = Rng::new(4);
    // y period 2.5 radii: 2 cells; then exactly 2 radii and below one radius: 1 cell.
    for (ly, cells_y) in [(0.5, 2u64), (0.4, 1), (0.15, 1)] {
        let per = Periodicity::<3>::none()
            .with_axis(0, -0.5, 0.5)
            .with_axis(1, 0.0, ly);
        let sources = rng.cloud::<3>(1200, [-0.5, 0.0, 0.0], [0.5, ly, 0.8]);
        let queries = rng.cloud::<3>(600, [-0.5, 0.0, -0.1], [0.5, ly, 0.9]);
        let grid = CellGrid::new(&sources, radius, &per);
        assert_eq!(grid.cells_per_axis()[0], 4);
        assert_eq!(grid.cells_per_axis()[1], cells_y);
        check(&queries, &sources, radius, &per);
        check(&sources, &sources, radius, &per);
    }
    // Three cells along x exactly (no repeated visits when c − 1 ≡ c + 1 would clash).
    let per = Periodicity::<3>::none()
        .with_axis(0, 0.0, 0.65)
        .with_axis(1, 0.0, 0.45);
    let sources = rng.cloud::<3>(800, [0.0; 3], [0.65, 0.45, 0.5]);
    assert_eq!(
        CellGrid::new(&sources, radius, &per).cells_per_axis()[..2],
        [3, 2]
    );
    check(&sources, &sources, radius, &per);
}

#[test]
fn thread_count_does_not_change_the_result() {
    let mut rng = Rng::new(5);
    let sources = rng.cloud::<3>(20000, [0.0; 3], [1.0; 3]);
    let per = Periodicity::<3>::none().with_axis(0, 0.0, 1.0);
    let run = |threads| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| build(&sources, &sources, 0.06, &per))
    };
    let one = run(1);
    let three = run(3);
    assert_eq!(one, three);
    assert!(one.total_pairs() > 10 * sources.len());
}

#[test]
fn queries_outside_the_sources() {
    let mut rng = Rng::new(6);
    let sources = rng.cloud::<2>(500, [0.0, 0.0], [1.0, 1.0]);
    let mut queries = rng.cloud::<2>(500, [-5.0, -5.0], [6.0, 6.0]);
    queries.extend([
        Vector::<2>::new(1e12, 0.5),
        Vector::<2>::new(-1e300, 1e300),
        Vector::<2>::new(1.04, 1.04),
        Vector::<2>::new(-0.05, 0.5),
    ]);
    let l = check(&queries, &sources, 0.08, &Periodicity::none());
    assert!(l.of(500).is_empty() && l.of(501).is_empty());
    let mut rng = Rng::new(7);
    let q3 = rng.cloud::<3>(400, [-3.0; 3], [4.0; 3]);
    let s3 = rng.cloud::<3>(400, [0.0; 3], [1.0; 3]);
    check(&q3, &s3, 0.2, &Periodicity::none());
}

#[test]
fn widely_spread_sources_use_sparse_cells() {
    let mut rng = Rng::new(8);
    let mut sources = rng.cloud::<3>(300, [0.0; 3], [1.0; 3]);
    sources.extend(rng.cloud::<3>(300, [5000.0; 3], [5001.0; 3]));
    let mut queries = rng.cloud::<3>(300, [0.0; 3], [1.0; 3]);
    queries.extend(rng.cloud::<3>(300, [5000.0; 3], [5001.0; 3]));
    let radius = 0.15;
    let grid = CellGrid::new(&sources, radius, &Periodicity::none());
    assert!(!grid.is_dense());
    assert!(CellGrid::new(&sources[..300], radius, &Periodicity::none()).is_dense());
    check(&queries, &sources, radius, &Periodicity::none());
    let per = Periodicity::<3>::none().with_axis(2, 0.0, 6000.0);
    assert!(!CellGrid::new(&sources, radius, &per).is_dense());
    check(&queries, &sources, radius, &per);
}

#[test]
fn empty_inputs() {
    let pts = Rng::new(9).cloud::<2>(10, [0.0; 2], [1.0; 2]);
    let none: Vec<Vector<2>> = Vec::new();
    let l = check(&pts, &none, 0.3, &Periodicity::none());
    assert_eq!((l.len(), l.total_pairs()), (10, 0));
    assert_eq!(l.offsets, vec![0; 11]);
    let l = check(&none, &pts, 0.3, &Periodicity::none());
    assert!(l.is_empty());
    assert_eq!(l.offsets, vec![0]);
    let l = check(
        &none,
        &none,
        0.3,
        &Periodicity::<2>::none().with_axis(0, 0.0, 1.0),
    );
    assert_eq!(l.offsets, vec![0]);
    assert!(cell_order(&none, 0.1).is_empty());
}

#[test]
fn cell_order_is_a_permutation_sorted_by_cell() {
    let mut rng = Rng::new(10);
    let mut pts = rng.cloud::<3>(2000, [-1.0, 0.0, 0.0], [1.0, 0.5, 0.3]);
    pts.extend_from_within(..100);
    let cell = 0.1;
    let order = cell_order(&pts, cell);
    let mut seen = vec![false; pts.len()];
    for &i in &order {
        assert!(!seen[i as usize]);
        seen[i as usize] = true;
    }
    assert!(seen.iter().all(|&s| s));
    let lo = pts.iter().fold([f64::INFINITY; 3], |m, p| {
        [m[0].min(p[0]), m[1].min(p[1]), m[2].min(p[2])]
    });
    let key = |i: u32| -> [i64; 3] {
        let p = pts[i as usize];
        [0, 1, 2].map(|k| ((p[k] - lo[k]) / cell).floor() as i64)
    };
    for w in order.windows(2) {
        let (a, b) = (key(w[0]), key(w[1]));
        assert!(a < b || (a == b && w[0] < w[1]), "{a:?} {b:?}");
    }
    let order2 = Rng::new(0).cloud::<2>(50, [0.0; 2], [1.0; 2]);
    assert_eq!(cell_order(&order2, 10.0), (0..50).collect::<Vec<u32>>());
}

#[test]
fn periodicity_wrap_and_displacement() {
    let per = Periodicity::<2>::none().with_axis(0, -1.0, 1.0);
    assert!(Periodicity::<2>::none().is_none() && !per.is_none());
    let w = per.wrap(&Vector::<2>::new(-1e-20 - 1.0, 5.0));
    assert!((-1.0..1.0).contains(&w[0]) && w[1] == 5.0);
    assert_eq!(
        per.wrap(&Vector::<2>::new(3.5, -7.0)),
        Vector::<2>::new(-0.5, -7.0)
    );
    assert_eq!(per.wrap(&Vector::<2>::new(1.0, 0.0))[0], -1.0);
    assert_eq!(per.wrap(&Vector::<2>::new(0.3, 0.0))[0], 0.3);
    let d = per.displacement(&Vector::<2>::new(0.9, 0.0), &Vector::<2>::new(-0.9, 0.5));
    assert!((d[0] + 0.2).abs() < 1e-12 && d[1] == -0.5);
    let d = per.displacement(&Vector::<2>::new(0.1, 0.0), &Vector::<2>::new(-0.2, 0.0));
    assert_eq!(d[0], 0.1 - -0.2);
    let d = per.displacement(&Vector::<2>::new(10.1, 0.0), &Vector::<2>::new(0.0, 0.0));
    assert!((d[0] - 0.1).abs() < 1e-12);
}

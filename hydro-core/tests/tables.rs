//! Lookup tables against an independent implementation (reference values
//! computed with SciPy's `PchipInterpolator` and `CubicSpline(bc_type =
//! "not-a-knot")`, which follow MATLAB's `pchip` and `spline`), hand-derived
//! cases, and finite differences.

use hydro_core::table::{Curve, Extrapolation, Method, Table};

const X: [f64; 5] = [0.0, 1.0, 2.5, 3.0, 5.0];
const Y: [f64; 5] = [0.0, 2.0, 2.5, 4.0, 3.0];
const Q: [f64; 4] = [0.3, 1.7, 2.9, 4.2];

fn curve(m: Method) -> Curve {
    Curve::new(&X, &Y, m, Extrapolation::FromLastTwoPoints).unwrap()
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * (1.0 + b.abs())
}

#[test]
fn pchip_matches_scipy() {
    let v = [
        0.7861999999999999,
        2.223888319088319,
        3.855076923076922,
        3.784,
    ];
    let d = [
        2.5086666666666666,
        0.17593162393162398,
        2.6861538461538466,
        -0.5400000000000001,
    ];
    let c = curve(Method::Cubic);
    for k in 0..4 {
        assert!(
            close(c.eval(Q[k], 0), v[k]),
            "{} vs {}",
            c.eval(Q[k], 0),
            v[k]
        );
        assert!(
            close(c.eval(Q[k], 1), d[k]),
            "{} vs {}",
            c.eval(Q[k], 1),
            d[k]
        );
    }
}

#[test]
fn spline_matches_scipy_not_a_knot() {
    let v = [
        1.0863815384615383,
        1.8929107692307694,
        3.651495384615384,
        6.774375384615388,
    ];
    let d = [
        2.768994871794872,
        -0.14731282051282069,
        3.413548717948718,
        -0.7116512820512826,
    ];
    let c = curve(Method::Spline);
    for k in 0..4 {
        assert!(
            close(c.eval(Q[k], 0), v[k]),
            "{} vs {}",
            c.eval(Q[k], 0),
            v[k]
        );
        assert!(
            close(c.eval(Q[k], 1), d[k]),
            "{} vs {}",
            c.eval(Q[k], 1),
            d[k]
        );
    }
}

#[test]
fn spline_reproduces_a_cubic_exactly() {
    let f = |x: f64| 2.0 * x.powi(3) - x * x + 0.5 * x - 3.0;
    let xs = [-1.0, 0.0, 0.5, 2.0, 3.0, 4.5];
    let ys: Vec<f64> = xs.iter().map(|x| f(*x)).collect();
    let c = Curve::new(&xs, &ys, Method::Spline, Extrapolation::FromLastPoint).unwrap();
    for x in [-0.7, 0.2, 1.3, 2.9, 4.4] {
        assert!((c.eval(x, 0) - f(x)).abs() < 1e-10);
        assert!((c.eval(x, 1) - (6.0 * x * x - 2.0 * x + 0.5)).abs() < 1e-9);
        assert!((c.eval(x, 2) - (12.0 * x - 2.0)).abs() < 1e-8);
    }
}

#[test]
fn pchip_of_monotone_data_stays_monotone() {
    let xs = [0.0, 0.1, 0.5, 2.0, 2.1, 5.0];
    let ys = [0.0, 0.0, 1.0, 1.1, 5.0, 5.0];
    let c = Curve::new(&xs, &ys, Method::Cubic, Extrapolation::FromLastPoint).unwrap();
    let mut last = f64::NEG_INFINITY;
    for k in 0..=1000 {
        let v = c.eval(5.0 * k as f64 / 1000.0, 0);
        assert!(v >= last - 1e-12, "not monotone at sample {k}");
        last = v;
    }
}

#[test]
fn linear_and_extrapolations_by_hand() {
    let c = curve(Method::Linear);
    assert!(close(c.eval(1.75, 0), 2.25));
    assert!(close(c.eval(1.75, 1), 1.0 / 3.0));
    // From last 2 points: secant of the end segment, even for a spline
    let s = curve(Method::Spline);
    assert!(close(s.eval(6.0, 0), 3.0 - 0.5));
    assert!(close(s.eval(-1.0, 0), -2.0));
    assert!(close(s.eval(-1.0, 1), 2.0));
    let h = Curve::new(&X, &Y, Method::Cubic, Extrapolation::FromLastPoint).unwrap();
    assert_eq!(h.eval(7.0, 0), 3.0);
    assert_eq!(h.eval(7.0, 1), 0.0);
}

#[test]
fn derivatives_match_finite_differences() {
    for m in [Method::Linear, Method::Cubic, Method::Spline] {
        let c = curve(m);
        for x in [0.2, 1.2, 2.7, 3.5, 4.9] {
            for order in 0..2 {
                let h = 1e-6;
                let fd = (c.eval(x + h, order) - c.eval(x - h, order)) / (2.0 * h);
                assert!(
                    (fd - c.eval(x, order + 1)).abs() < 1e-5,
                    "{m:?} order {order} at {x}"
                );
            }
        }
    }
}

#[test]
fn bad_tables_are_refused() {
    let e =
        |x: &[f64], y: &[f64], m| Curve::new(x, y, m, Extrapolation::FromLastPoint).unwrap_err();
    assert!(e(&[0.0, 1.0, 1.0], &[1.0, 2.0, 3.0], Method::Linear).contains("strictly increasing"));
    assert!(e(&[0.0, 1.0], &[1.0], Method::Linear).contains("2 breakpoints but 1"));
    assert!(e(&[0.0], &[1.0], Method::Cubic).contains("at least 2 points"));
    assert!(e(&[0.0, 1.0], &[1.0, 2.0], Method::Spline).contains("at least 3 points"));
    assert!(e(&[0.0, 1.0], &[1.0, f64::NAN], Method::Linear).contains("finite"));
    assert!(
        Table::new1(&[0.0, 1.0], &[0.0, 1.0], "Quadratic", "From last point")
            .unwrap_err()
            .contains("unknown interpolation")
    );
    assert!(
        Table::new2(
            &[0.0, 1.0],
            &[0.0, 1.0],
            &[vec![0.0, 1.0]],
            "Linear",
            "From last point"
        )
        .unwrap_err()
        .contains("2x2")
    );
}

#[test]
fn bilinear_table_by_hand_and_its_partials() {
    // z = 1 + 2x + 3y + 4xy is reproduced exactly by bilinear interpolation
    let xs = [0.0, 1.0, 3.0];
    let ys = [0.0, 2.0];
    let f = |x: f64, y: f64| 1.0 + 2.0 * x + 3.0 * y + 4.0 * x * y;
    let z: Vec<Vec<f64>> = xs
        .iter()
        .map(|x| ys.iter().map(|y| f(*x, *y)).collect())
        .collect();
    let t = Table::new2(&xs, &ys, &z, "Linear", "From last 2 points").unwrap();
    for (x, y) in [(0.5, 1.0), (2.0, 0.3), (2.9, 1.9)] {
        assert!((t.eval2(x, y, 0, 0) - f(x, y)).abs() < 1e-12);
        assert!((t.eval2(x, y, 1, 0) - (2.0 + 4.0 * y)).abs() < 1e-12);
        assert!((t.eval2(x, y, 0, 1) - (3.0 + 4.0 * x)).abs() < 1e-12);
        assert!((t.eval2(x, y, 1, 1) - 4.0).abs() < 1e-12);
    }
    let s = Table::new2(
        &[0.0, 1.0, 2.0, 4.0],
        &[0.0, 1.0, 3.0],
        &[
            vec![0.0, 1.0, 2.0],
            vec![1.0, 3.0, 2.0],
            vec![2.0, 2.0, 5.0],
            vec![0.0, 1.0, 1.0],
        ],
        "Spline",
        "From last point",
    )
    .unwrap();
    let h = 1e-6;
    let (x, y) = (1.3, 1.7);
    let fdx = (s.eval2(x + h, y, 0, 0) - s.eval2(x - h, y, 0, 0)) / (2.0 * h);
    let fdy = (s.eval2(x, y + h, 0, 0) - s.eval2(x, y - h, 0, 0)) / (2.0 * h);
    assert!((fdx - s.eval2(x, y, 1, 0)).abs() < 1e-6);
    assert!((fdy - s.eval2(x, y, 0, 1)).abs() < 1e-6);
}

//! The predefined fluids against the values tabulated in `fluids.json`
//! (computed by MathWorks' correlations, 5-6 significant digits), and the
//! mixture bulk modulus against the worked example there.

use hydro_core::fluid::{STOCK_FLUIDS, mixture_bulk_modulus, stock_fluid};

fn data() -> serde_json::Value {
    serde_json::from_str(include_str!("data/fluids.json")).unwrap()
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

#[test]
fn every_stock_fluid_matches_its_tables_at_every_temperature() {
    let d = data();
    let fluids = d["fluids"].as_array().unwrap();
    assert_eq!(fluids.len(), STOCK_FLUIDS.len());
    for f in fluids {
        let name = f["name"].as_str().unwrap();
        let fluid = stock_fluid(name).unwrap();
        for (key, scale, pick) in [
            ("density_kg_m3", 1.0, 0),
            ("viscosity_cSt", 1e-6, 1),
            ("bulk_modulus_Pa_table", 1.0, 2),
        ] {
            for row in f[key].as_array().unwrap() {
                let t = row[0].as_f64().unwrap();
                let want = row[1].as_f64().unwrap() * scale;
                if t <= fluid.pour_point {
                    assert!(fluid.properties(t, 0.0).is_err());
                    continue;
                }
                let p = fluid.properties(t, 0.0).unwrap();
                let got = [p.rho, p.nu, p.beta][pick];
                assert!(
                    close(got, want, 6e-5),
                    "{name} {key} at {t} C: {got} vs {want}"
                );
            }
        }
    }
}

#[test]
fn temperature_range_is_checked_with_exclusive_lower_bound() {
    let f = stock_fluid("Skydrol LD-4").unwrap();
    assert!(f.properties(-62.0, 0.005).is_err());
    assert!(f.properties(-61.9, 0.005).is_ok());
    assert!(f.properties(250.0, 0.005).is_ok());
    let e = f.properties(251.0, 0.005).unwrap_err();
    assert!(e.contains("outside the range of `Skydrol LD-4`"), "{e}");
    assert!(
        stock_fluid("Ketchup")
            .unwrap_err()
            .contains("unknown fluid `Ketchup`")
    );
}

#[test]
fn mixture_bulk_modulus_matches_worked_example() {
    let d = data();
    let ex = &d["air_formula"]["worked_example"];
    let el = ex["E_l_Pa"].as_f64().unwrap();
    let p75 = stock_fluid("Skydrol LD-4")
        .unwrap()
        .properties(75.0, 0.005)
        .unwrap();
    assert!(close(p75.beta, el, 1e-4));
    for row in ex["E_Pa_at_gauge_p"].as_array().unwrap() {
        let (p, want) = (row[0].as_f64().unwrap(), row[1].as_f64().unwrap());
        let (e, de) = mixture_bulk_modulus(el, 0.005, p, 1.4);
        assert!(close(e, want, 1e-4), "E at {p} Pa: {e} vs {want}");
        let h = 1e-3 * (p.abs() + 1e4);
        let fd = (mixture_bulk_modulus(el, 0.005, p + h, 1.4).0
            - mixture_bulk_modulus(el, 0.005, p - h, 1.4).0)
            / (2.0 * h);
        assert!(close(de, fd, 1e-5), "dE/dp at {p}: {de} vs {fd}");
    }
    // no gas: the liquid's modulus, flat in p
    assert_eq!(mixture_bulk_modulus(el, 0.0, 1e6, 1.4), (el, 0.0));
}

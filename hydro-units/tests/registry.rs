//! Registry tests against independently known conversion factors.

use hydro_units::{Registry, UnitError, convert, default_registry, to_si};

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * b.abs().max(1e-300)
}

#[test]
fn registry_lists_every_manual_unit() {
    let manual = [
        "m", "kg", "s", "C", "K", "rad", "cm", "mm", "km", "in", "ft", "mi", "yd", "l", "gal", "g",
        "mg", "lbm", "oz", "slug", "N", "lbf", "dyn", "lb", "min", "hr", "deg", "rev", "mph",
        "fpm", "fps", "rpm", "J", "Btu", "W", "HP", "V", "A", "F", "H", "Ohm", "Pa", "bar", "psi",
        "atm", "lpm", "gpm", "Poise", "cP", "reyn", "St", "cSt", "Newt",
    ];
    let names: Vec<String> = default_registry()
        .units()
        .into_iter()
        .map(|u| u.name)
        .collect();
    for m in manual {
        assert!(names.iter().any(|n| n == m), "missing {m}");
        assert!(default_registry().parse(m).is_ok(), "{m} does not parse");
    }
    let m = &default_registry().units()[0];
    assert_eq!(
        (m.name.as_str(), m.conversion, m.expression.as_str()),
        ("m", 1.0, "m")
    );
}

#[test]
fn units_convert_with_known_factors() {
    assert!(close(to_si(1.0, "bar").unwrap(), 1e5));
    assert!(close(to_si(1.0, "psi").unwrap(), 6894.757293168361));
    assert!(close(to_si(1.0, "lpm").unwrap(), 1e-3 / 60.0));
    assert!(close(to_si(1.0, "gpm").unwrap(), 3.785411784e-3 / 60.0));
    assert!(close(
        to_si(1.0, "rpm").unwrap(),
        2.0 * std::f64::consts::PI / 60.0
    ));
    assert!(close(to_si(1.0, "cSt").unwrap(), 1e-6));
    assert!(close(to_si(1.0, "HP").unwrap(), 745.69987158227));
    assert!(close(to_si(2.0, "cm^2").unwrap(), 2e-4));
    assert!(close(to_si(1.0, "MPa").unwrap(), 1e6));
    assert!(close(to_si(1.0, "Pa/m^3/s").unwrap(), 1.0));
    assert!(close(to_si(1.0, "kg*m/s^2").unwrap(), 1.0));
    assert!(close(to_si(3.0, "1/min").unwrap(), 0.05));
    assert!(close(convert(1.0, "atm", "bar").unwrap(), 1.01325));
    assert!(close(convert(1.0, "ft", "in").unwrap(), 12.0));
    assert!(close(convert(1.0, "Newt", "cSt").unwrap(), 645.16));
    assert!(close(
        convert(1.0, "reyn", "cP").unwrap(),
        6894757.293168361
    ));
}

#[test]
fn affine_temperatures_convert_with_offset() {
    assert!(close(to_si(75.0, "degC").unwrap(), 348.15));
    assert!(close(convert(212.0, "degF", "degC").unwrap(), 100.0));
    assert!(matches!(
        default_registry().parse("degC/s"),
        Err(UnitError::Syntax { .. })
    ));
}

#[test]
fn dimensions_are_checked() {
    let e = convert(1.0, "bar", "m^3/s").unwrap_err();
    assert_eq!(e.to_string(), "cannot convert `bar` to `m^3/s`");
    assert!(convert(1.0, "N*m", "J").is_ok());
    // angle is compatible with dimensionless
    assert!(close(
        convert(60.0, "rpm", "1/s").unwrap(),
        2.0 * std::f64::consts::PI
    ));
    assert!(close(convert(1.0, "Pa*m^3/rad", "N*m").unwrap(), 1.0));
}

#[test]
fn unknown_unit_suggests_near_name() {
    let e = default_registry().parse("psl").unwrap_err();
    assert_eq!(e.to_string(), "unknown unit `psl`; did you mean `psi`?");
    assert!(matches!(
        default_registry().parse("m^"),
        Err(UnitError::Syntax { .. })
    ));
    assert!(matches!(
        default_registry().parse("m-2"),
        Err(UnitError::Syntax { .. })
    ));
    assert!(matches!(
        default_registry().parse("(m"),
        Err(UnitError::Syntax { .. })
    ));
    assert!(close(to_si(1.0, "m^-2").unwrap(), 1.0));
    assert!(close(to_si(1.0, "mm^+2").unwrap(), 1e-6));
}

#[test]
fn user_dimension_and_unit_follow_manual_commands() {
    let mut r = Registry::standard();
    r.add_dimension("money", "EUR").unwrap();
    r.add_unit("cent", 0.01, "EUR").unwrap();
    assert!(close(r.convert(250.0, "cent", "EUR").unwrap(), 2.5));
    assert_eq!(
        r.add_unit("cm", 0.01, "m"),
        Err(UnitError::Duplicate("cm".into()))
    );
    assert_eq!(
        r.add_unit("1x", 1.0, "m"),
        Err(UnitError::InvalidName("1x".into()))
    );
    assert!(matches!(
        r.add_unit("neg", -1.0, "m"),
        Err(UnitError::BadConversion { .. })
    ));
    assert!(r.convert(1.0, "EUR", "m").is_err());
    let mut e = Registry::empty();
    e.add_dimension("length", "m").unwrap();
    e.add_unit("cm", 0.01, "m").unwrap();
    let rows = e.units();
    assert_eq!(rows[1].name, "cm");
    assert_eq!(rows[1].expression, "m");
}

#[test]
fn dimensions_read_as_derived_units() {
    let reg = hydro_units::default_registry();
    let name = |u: &str| reg.describe(reg.parse(u).unwrap().dim);
    assert_eq!(name("kg/(m*s^2)"), "Pa");
    assert_eq!(name("kg*m/s^2"), "N");
    assert_eq!(name("l/min"), "m^3/s");
    assert_eq!(name("kg/(m^4*s)"), "Pa*s/m^3");
    assert_eq!(name("kg/s"), "N*s/m");
    assert_eq!(name("kg/m"), "kg/m");
    assert_eq!(name("1/(m*s)"), "1/(m*s)");
    assert_eq!(name("1"), "1");
}

#[test]
fn misspelt_units_get_the_unit_meant() {
    let reg = hydro_units::default_registry();
    let msg = |u: &str| reg.parse(u).unwrap_err().to_string();
    assert_eq!(msg("cm2"), "unknown unit `cm2`; did you mean `cm^2`?");
    assert_eq!(msg("mn"), "unknown unit `mn`; did you mean `min`?");
    assert_eq!(msg("bra"), "unknown unit `bra`; did you mean `bar`?");
    assert_eq!(msg("minute"), "unknown unit `minute`; did you mean `min`?");
}

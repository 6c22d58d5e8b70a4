//! An independent importer: the `fmi` crate (0.8) loads the real `Arm26.fmu` and reproduces
//! the native run. Behind the `fmi-crate` feature (it needs libclang to build):
//! `cargo test --release --features fmi-crate --test fmi_crate`.
#![cfg(feature = "fmi-crate")]

mod common;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;

struct Sink;
impl log::Log for Sink {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, r: &log::Record) {
        if r.level() <= log::Level::Warn {
            eprintln!("[{}] {}: {}", r.level(), r.target(), r.args());
        }
    }
    fn flush(&self) {}
}

#[test]
fn the_fmi_crate_imports_the_fmu_and_reproduces_the_native_run() {
    let _ = log::set_logger(&Sink);
    log::set_max_level(log::LevelFilter::Warn);
    let import =
        fmi::import::from_path::<Fmi2Import>(common::fmu_path()).unwrap_or_else(|e| panic!("{e}"));
    let md = import.model_description();
    assert_eq!(md.guid, common::guid());
    let vr = |n: &str| {
        md.model_variables
            .variables
            .iter()
            .find(|v| v.name == n)
            .map(|v| v.value_reference)
            .unwrap_or_else(|| panic!("{n}"))
    };
    let stim: Vec<u32> = arm26::model::MUSCLE_NAMES
        .iter()
        .map(|m| vr(&format!("{m}.u")))
        .collect();
    let elbow = [vr("elbow.angle")];
    let mut inst = import
        .instantiate_cs("fmi-crate", false, true)
        .unwrap_or_else(|e| panic!("{e}"));
    Common::setup_experiment(&mut inst, None, 0.0, Some(1.0)).expect("setup");
    Common::enter_initialization_mode(&mut inst).expect("enter");
    Common::exit_initialization_mode(&mut inst).expect("exit");
    let mut via = Vec::new();
    for k in 0..1000 {
        let t = k as f64 * 1e-3;
        inst.set_real(&stim, &arm26::reference::stimulation(t))
            .expect("u");
        inst.do_step(t, 1e-3, true).expect("step");
        let mut out = [0.0];
        inst.get_real(&elbow, &mut out).expect("get");
        via.push(out[0]);
    }
    Common::terminate(&mut inst).expect("terminate");
    let model = arm26::model::Arm26::new(arm26::model::ArmParams::default()).expect("model");
    let init = arm26::reference::initial_conditions();
    let mut sim = arm26::simulation::Simulation::new(model, &init).expect("sim");
    for (k, got) in via.iter().enumerate() {
        let t = k as f64 * 1e-3;
        for (i, u) in arm26::reference::stimulation(t).iter().enumerate() {
            sim.set_stimulation(i, *u).expect("u");
        }
        sim.step_to(t + 1e-3).expect("step");
        assert_eq!(*got, sim.elbow_angle(), "step {k}");
    }
}

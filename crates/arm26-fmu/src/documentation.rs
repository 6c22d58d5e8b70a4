//! `documentation/index.html` of the FMU: what the model is, the equations in short, sign
//! conventions, what each input does, and the variable table (generated from it).

use super::variables::{self, Causality, Type};

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn num(v: Option<f64>) -> String {
    v.map_or_else(String::new, |x| format!("{x}"))
}

/// A unit for the table, with its display unit ("rad (deg)").
fn unit(u: Option<&str>) -> String {
    let display = variables::DISPLAY_UNITS.iter().find(|d| u == Some(d.0));
    match (u, display) {
        (Some(u), Some(d)) => format!("{u} ({})", d.1),
        (u, _) => u.unwrap_or("").to_owned(),
    }
}

/// The page.
pub fn index_html() -> String {
    let mut rows = String::new();
    for v in variables::table() {
        let ty = match v.ty() {
            Type::Real => "Real",
            Type::Boolean => "Boolean",
        };
        let start = match (v.ty(), v.start()) {
            (Type::Boolean, Some(s)) => {
                if s != 0.0 {
                    "true".into()
                } else {
                    "false".into()
                }
            }
            (_, s) => num(s),
        };
        rows.push_str(&format!(
            "<tr><td>{}</td><td><code>{}</code></td><td>{:?}</td><td>{ty}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            v.vr,
            esc(&v.name().to_string()),
            v.causality(),
            unit(v.unit()),
            num(v.min()),
            num(v.max()),
            start,
            esc(&v.description().to_string())
        ));
    }
    let count = |c| variables::table().filter(|v| v.causality() == c).count();
    let (n_in, n_out, n_par) = (
        count(Causality::Input),
        count(Causality::Output),
        count(Causality::Parameter),
    );
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>Arm26 FMU</title>
<style>body{{font-family:sans-serif;max-width:70em;margin:auto}}table{{border-collapse:collapse;font-size:85%}}td,th{{border:1px solid #ccc;padding:2px 6px;vertical-align:top}}</style>
</head><body>
<h1>Arm26: a neuro-musculoskeletal arm (FMI 2.0 Co-Simulation)</h1>
<p>The plant of Stollenmaier, Ilg &amp; Haeufle (2020), <i>Predicting perturbed human arm
movements in a neuro-musculoskeletal model</i>, Front. Bioeng. Biotechnol. 8:308: two
revolute joints (shoulder lockable), six Hill-type muscle&ndash;tendon units after Haeufle et
al. (2014) with serial damping, Hatze activation dynamics with fibre-length dependence,
via-ellipse muscle paths after Hammer et al. (2019), muscle&ndash;bone contact forces and
joint constraint forces. Parameters: the Haeufle group's 2019 Arm26 model. Version {version},
GUID <code>{guid}</code>.</p>

<h2>Equations in short</h2>
<ul>
<li>Activation (Hatze): &gamma;&#775; = m (u &minus; &gamma;); q = (q0 + (&rho;&gamma;)<sup>&nu;</sup>)/(1 + (&rho;&gamma;)<sup>&nu;</sup>),
&rho; = c &eta; (k&minus;1) &#8467;/(k&minus;&#8467;), &#8467; = l<sub>CE</sub>/l<sub>CE,opt</sub>.</li>
<li>Muscle (Haeufle 2014): CE &parallel; PEE in series with SEE &parallel; SDE; the force balance
F<sub>CE</sub>(v) + F<sub>PEE</sub> = F<sub>SEE</sub> + F<sub>SDE</sub>(v) is solved in closed form for
v = l&#775;<sub>CE</sub> (concentric and eccentric Hill branches). F<sub>MTU</sub> = F<sub>SEE</sub> + F<sub>SDE</sub>.</li>
<li>Paths: origin &rarr; via-ellipse 1 &rarr; via-ellipse 2 &rarr; insertion, the shortest polyline
through the ellipses (planar slots); l<sub>MTU</sub>, moment arms r = &minus;&part;l<sub>MTU</sub>/&part;&theta;,
contact force F<sub>c</sub> = F<sub>MTU</sub> (&ecirc;<sub>A</sub> + &ecirc;<sub>B</sub>) at an active ellipse.</li>
<li>Skeleton: M(&theta;) &theta;&#776; + C(&theta;,&theta;&#775;) + G(&theta;) = &Sigma; F<sub>MTU</sub> r + &tau;<sub>ext</sub> &minus; b &theta;&#775;,
with the shoulder optionally locked. Joint constraint force on the distal segment:
F<sub>J</sub> = m a<sub>CoM</sub> &minus; m g &minus; &Sigma; F<sub>muscles on the segment</sub> (+ F<sub>J,elbow</sub> for the upper arm).</li>
<li>Integration: an explicit Runge&ndash;Kutta pair (rtol = parameter <code>tolerance</code>, atol = 1e-3 &middot; rtol):
Bogacki&ndash;Shampine 3(2) for rtol &ge; 1e-6, Dormand&ndash;Prince 5(4) below; falling back to a
Rosenbrock 2(3) method where it detects stiffness; inputs are held constant over each step.</li>
</ul>

<h2>Conventions</h2>
<ul>
<li>SI units throughout (dimensionless quantities in the unit 1); angles and angular
velocities are displayed in degrees (display units deg, deg/s). Angles are <b>flexion positive</b>: shoulder anteversion and elbow
flexion positive, 0 = arm hanging straight down. Torques are flexion positive.</li>
<li>Forces and points are in the thorax frame's movement plane: x anterior, z superior.
Constraint forces act on the distal segment (shoulder: on the upper arm from the thorax;
elbow: on the forearm from the upper arm).</li>
<li>Defaults are the paper's setting: shoulder locked at 30&deg;, no gravity (horizontal
plane), elbow at 60&deg;, the stimulation of the reference flexion's hold phase.</li>
</ul>

<h2>Inputs</h2>
<ul>
<li><code>&lt;muscle&gt;.u</code>: neural stimulation. A value outside [0, 1] is clamped (paper eq. 1);
NaN is refused. The first clamp of each stimulation in a run (since instantiation or
<code>fmi2Reset</code>) logs a warning and returns fmi2Warning; later clamps of it are only
counted, and <code>fmi2Terminate</code> logs the count of every clamped stimulation in one
warning (and returns fmi2Warning). The counts are not part of an FMU state.
<br><b>Before and after initialization.</b> The stimulations set before
<code>fmi2ExitInitializationMode</code> (or their start values) set the initial state:
&gamma; = u, and each fibre length at the static equilibrium of its muscle&ndash;tendon unit
for that u at the initial posture. Stimulations set after
<code>fmi2ExitInitializationMode</code> do not change the initial state: from there on they
drive the activation dynamics (&gamma;&#775; = m (u &minus; &gamma;)) and reach the forces only
through &gamma;.</li>
<li><code>&lt;joint&gt;.external_torque</code>: a pure couple on the joint (perturbation torque, exoskeleton
interaction torque).</li>
<li><code>&lt;joint&gt;.extra_damping</code>: adds &minus;b&middot;&theta;&#775; on the joint (the paper's damping perturbations;
negative values allowed).</li>
<li><code>&lt;joint&gt;.extra_inertia</code>: rotational inertia added to the distal segment (the paper's
inertia perturbations); a value making the total inertia non-positive is refused with fmi2Error.</li>
</ul>
<h2>Dependencies (ModelStructure)</h2>
<p>In a communication step the accelerations and the joint constraint forces depend
directly on the six joint inputs, and each <code>u_seen</code> on its stimulation; all other
outputs depend on the state only (<code>Outputs</code>). At initialization
(<code>InitialUnknowns</code>) the outputs also depend on the stimulations and on parameters,
which set the initial state: a muscle's outputs on its stimulation, its own parameters and
the joints and segments its path spans; the joint outputs on the muscles crossing the
joint; the accelerations and constraint forces on all of them, the joint inputs and the
skeleton. The declared sets are the union over all parameter settings.</p>

<h2>Errors</h2>
<p>Refused values, calls in the wrong state and integrator failures return fmi2Error with
a log line (category logStatusError, always sent); the instance keeps its state. A failed
fmi2DoStep keeps the state before the step (retrievable with fmi2GetFMUstate). Requires
glibc &ge; 2.34 on Linux x86_64.</p>

<h2>Variables ({n_in} inputs, {n_out} outputs, {n_par} parameters)</h2>
<table><tr><th>vr</th><th>name</th><th>causality</th><th>type</th><th>unit</th><th>min</th><th>max</th><th>start</th><th>description</th></tr>
{rows}</table>
</body></html>
"#,
        version = env!("CARGO_PKG_VERSION"),
        guid = super::guid(),
    )
}

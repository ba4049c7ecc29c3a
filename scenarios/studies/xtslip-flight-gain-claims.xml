<scenario name="xtslip-flight-gain-claims">
  <description>[P1] 3.2: which of the XTSLIP claims hold for which flight-leg PD, over the leg's natural frequency omega and damping ratio zeta about the hip (issue 20; docs/reproduction.md, "Which flight gains make the XTSLIP claims true")</description>
  <!-- The configuration each claim starts from: Table 1 XTSLIP (k~ 20, no
       damping), VPPC-FP with aVPPC at r_VPP 0.05 m, VBLA mu 0.27, dead-beat
       height control at 1.125 m, the flight PD saturated at 400 N m ([P1]
       2.4.1). At the base point (the run option base) the PD has vppsim's default
       gains, kp 8000 N m/rad and kd 500 N m s/rad (omega 31.6 rad/s, zeta
       0.99); each grid point gives omega and zeta instead. omega and zeta stay
       fixed where a probe changes the leg (the leg-mass ratio p): the gains
       follow the leg's inertia about the hip, so that the leg is placed alike. -->
  <model type="xtslip"/>
  <control>
    <leg_placement><vbla mu="0.27"/></leg_placement>
    <hip_torque><vppc r_vpp="0.05" gamma="0"/></hip_torque>
    <vpp_adaptation><fixed/></vpp_adaptation>
    <height><rest_length_at_mlc apex_height="1.125"/></height>
    <flight_hip><pd max_torque="400"/></flight_hip>
  </control>
  <initial><apex height="1.125"/></initial>
  <simulate engine="native"/>
  <analysis><stability/></analysis>
  <sweep metrics="claims">
    <parameter path="control/flight_hip/pd@omega" values="10rad/s 12rad/s 14rad/s 17rad/s 20rad/s 24rad/s 28rad/s 34rad/s 40rad/s 48rad/s 56rad/s 67rad/s 80rad/s"/>
    <parameter path="control/flight_hip/pd@zeta" from="0.25" to="1.5" steps="11"/>
  </sweep>
  <claims>
    <!-- (a) [P1] 3.2.2. TSLIP on the same mu grid at r_VPP 0.05 m is stable at
         5 points, mu 0.33-0.37 (`vppsim sweep scenarios/tslip-fig4-fp-map.xml` with
         the mu axis set from 0.16 to 0.4 in 25 steps): "smaller" is at most 4
         stable points. "Near 0.27" is within two grid steps, 0.25-0.29. The width
         of the stable set is reported. -->
    <claim name="a_fp_stable_set" text="[P1] 3.2.2: the XTSLIP VPPC-FP stable set over mu (k~ 20) is non-empty and smaller than TSLIP's, with its best mu near 0.27">
      <probe name="fp" metrics="lambda_max">
        <parameter path="control/leg_placement/vbla@mu" from="0.16" to="0.4" steps="25"/>
      </probe>
      <condition name="stable_points" probe="fp" measure="count" below="1" at_least="1" at_most="4"/>
      <condition name="stable_width" probe="fp" measure="span" below="1"/>
      <condition name="best_mu" probe="fp" measure="argmin" at_least="0.25" at_most="0.29"/>
      <condition name="best_lambda" probe="fp" measure="min"/>
    </claim>
    <!-- (b) [P1] 3.2.2: none of the grid's mu may be stable; a point without a
         fixed point has no stable gait and counts as not stable. -->
    <claim name="b_none_at_k10" text="[P1] 3.2.2: no stable VPPC-FP mu at k~ 10">
      <probe name="fp_k10" metrics="lambda_max">
        <set path="model/leg@relative_stiffness" value="10"/>
        <parameter path="control/leg_placement/vbla@mu" from="0.16" to="0.4" steps="13"/>
      </probe>
      <condition name="stable_points" probe="fp_k10" measure="count" below="1" at_most="0"/>
      <condition name="best_lambda" probe="fp_k10" measure="min"/>
    </claim>
    <!-- (c) [P1] 3.2.1, Fig. 9 (VPPC-LQR, mu 0.29): lambda_max at p 0.325 is
         below that at p 0.05. "Slightly" is not tested: the change is reported. -->
    <claim name="c_leg_mass" text="[P1] 3.2.1: lambda_max of VPPC-LQR falls slightly as the leg-mass ratio p grows (Fig. 9)">
      <probe name="lqr_p" metrics="lambda_max">
        <control><vpp_adaptation><lqr/></vpp_adaptation></control>
        <set path="control/leg_placement/vbla@mu" value="0.29"/>
        <parameter path="model@leg_mass_ratio" values="0.05 0.2 0.325"/>
      </probe>
      <condition name="change" probe="lqr_p" measure="change" at_most="0"/>
    </claim>
    <!-- (d) [P1] 3.2.3, Fig. 12(a) (mu 0.27): "mostly raises" read as: each of
         the three curves ends higher at d~ 0.2 than it starts at d~ 0. (At 0.3 the
         height law finds no rest length, so 0.2 is the last point.) -->
    <claim name="d_damping" text="[P1] 3.2.3: leg damping mostly raises the eigenvalues (Fig. 12a: aVPPC-LQR, eVPPC-LQR, VPPC-FP)">
      <probe name="alqr" metrics="lambda_max">
        <control><vpp_adaptation><lqr/></vpp_adaptation></control>
        <parameter path="model/leg@damping_ratio" values="0 0.1 0.2"/>
      </probe>
      <probe name="elqr" metrics="lambda_max">
        <control><hip_torque><evppc r_vpp="0.05" gamma="0"/></hip_torque><vpp_adaptation><lqr/></vpp_adaptation></control>
        <parameter path="model/leg@damping_ratio" values="0 0.1 0.2"/>
      </probe>
      <probe name="fp" metrics="lambda_max">
        <parameter path="model/leg@damping_ratio" values="0 0.1 0.2"/>
      </probe>
      <condition name="alqr_change" probe="alqr" measure="change" at_least="0"/>
      <condition name="elqr_change" probe="elqr" measure="change" at_least="0"/>
      <condition name="fp_change" probe="fp" measure="change" at_least="0"/>
    </claim>
    <!-- (e) [P1] 3.2.3, Fig. 12(a): "about equal" is within 5 % at each damping
         ratio; the largest difference is reported. -->
    <claim name="e_avppc_evppc" text="[P1] 3.2.3: aVPPC and eVPPC give about the same eigenvalues (VPPC-LQR, mu 0.27, d~ 0-0.2)">
      <probe name="alqr" metrics="lambda_max">
        <control><vpp_adaptation><lqr/></vpp_adaptation></control>
        <parameter path="model/leg@damping_ratio" values="0 0.1 0.2"/>
      </probe>
      <probe name="elqr" metrics="lambda_max">
        <control><hip_torque><evppc r_vpp="0.05" gamma="0"/></hip_torque><vpp_adaptation><lqr/></vpp_adaptation></control>
        <parameter path="model/leg@damping_ratio" values="0 0.1 0.2"/>
      </probe>
      <condition name="difference" probe="alqr" other="elqr" measure="max_relative_difference" at_most="0.05"/>
    </claim>
    <!-- (f) [P1] 3.2.3, Fig. 11 (d~ 0.1, apex perturbation [3 m/s, 30 deg,
         50 deg/s], accuracy 1e-8, 30 s): every signal within 5 % of its initial
         deviation (the settling time of docs/conventions.md). "About 2 s" is
         read as at most 3 s, "within 15 s" as at most 15 s; a signal that never
         settles fails the claim. -->
    <claim name="f_fig11_settling" text="[P1] 3.2.3: VPPC-LQR (mu 0.29) removes the Fig. 11 perturbation in about 2 s, VPPC-FP (mu 0.27) within 15 s">
      <probe name="lqr" metrics="settling_time.trunk_angle settling_time.vx settling_time.trunk_rate">
        <control><vpp_adaptation><lqr/></vpp_adaptation></control>
        <set path="control/leg_placement/vbla@mu" value="0.29"/>
        <set path="model/leg@damping_ratio" value="0.1"/>
        <set path="initial/apex@vx" value="3"/>
        <set path="initial/apex@trunk_angle" value="120deg"/>
        <set path="initial/apex@trunk_rate" value="50deg/s"/>
        <set path="simulate@hops" value="1000"/>
        <set path="simulate@max_time" value="30"/>
        <set path="simulate@accuracy" value="1e-8"/>
      </probe>
      <probe name="fp" metrics="settling_time.trunk_angle settling_time.vx settling_time.trunk_rate">
        <set path="model/leg@damping_ratio" value="0.1"/>
        <set path="initial/apex@vx" value="3"/>
        <set path="initial/apex@trunk_angle" value="120deg"/>
        <set path="initial/apex@trunk_rate" value="50deg/s"/>
        <set path="simulate@hops" value="1000"/>
        <set path="simulate@max_time" value="30"/>
        <set path="simulate@accuracy" value="1e-8"/>
      </probe>
      <condition name="lqr_slowest" probe="lqr" measure="max" at_most="3"/>
      <condition name="lqr_unsettled" probe="lqr" measure="undefined" at_most="0"/>
      <condition name="fp_slowest" probe="fp" measure="max" at_most="15"/>
      <condition name="fp_unsettled" probe="fp" measure="undefined" at_most="0"/>
    </claim>
  </claims>
  <!-- What the verdicts of docs/reproduction.md rest on, measured on the full
       map (2026-12-17) and checked by the coarse version in the tests (the
       omega axis cut to 28 and 40 rad/s): no gains make every claim hold, and
       aVPPC and eVPPC agree within 1.3 % everywhere; two points of the map. -->
  <expect>
    <less metric="claims_held" at="all" than="4"/>
    <less metric="claim.e_avppc_evppc.difference" at="all" than="0.014"/>
    <near metric="claim.a_fp_stable_set.best_lambda" at="control/flight_hip/pd@omega=28rad/s control/flight_hip/pd@zeta=1" value="0.76298" tolerance="1e-4"/>
    <near metric="claim.c_leg_mass.change" at="control/flight_hip/pd@omega=28rad/s control/flight_hip/pd@zeta=1" value="0.14935" tolerance="1e-4"/>
    <near metric="claim.d_damping.fp_change" at="control/flight_hip/pd@omega=40rad/s control/flight_hip/pd@zeta=1" value="0.010133" tolerance="1e-4"/>
    <near metric="claim.d_damping" at="control/flight_hip/pd@omega=40rad/s control/flight_hip/pd@zeta=1" value="1" tolerance="0"/>
  </expect>
</scenario>

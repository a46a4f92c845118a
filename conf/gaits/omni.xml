<?xml version="1.0"?>
<!--
  omni: the hand-set omnidirectional sinusoidal gait (schema in docs/motion.md). Angles in degrees.
  x = 2*pi*frequency*t. The left foot is in the air for sin(x) > 0, the right one for sin(x) < 0.
  Set from the Nao's geometry (thigh 0.12 m, shank 0.10 m), then tuned by hand in 10 s trials in
  roost-server's in-process simulation (test/bench/bench_motion_trials.cpp, BM_Walk; figures in
  docs/motion.md): frequency, the sideways swing, the turning swing and its phase, and the extra lift, stance
  width and arm abduction while turning or stepping sideways; <speed> is calibrated to what the robot then
  achieves at full amplitude.
-->
<gait name="omni" frequency="2.3" ramp="0.5" rest="walk_ready">
  <!-- The request that gives full amplitude (m/s, m/s, rad/s), and how fast the request may change. -->
  <speed vx="0.3" vy="0.16" omega="0.9"/>
  <rate vx="0.6" vy="0.4" omega="2.0"/>
  <!-- Gyro/accelerometer feedback on the ankles and hips (balance.hpp); switch with enabled. -->
  <balance enabled="true" ankle_pitch_gyro="0.05" ankle_roll_gyro="0.05" hip_pitch_acc="0.5"
           hip_roll_acc="0.5" max="6" filter="0.5"/>

  <!-- Step in place. Lifting a leg: hip +12*h, knee -24*h, ankle +12*h (the foot stays level, about 3 cm of
       clearance) with h = max(sin x, 0) for the left leg and max(-sin x, 0) for the right one, each taken to
       two harmonics: h ~ 1/pi + sin(x)/2 + (2/(3 pi)) sin(2x - 90). Rest posture: hip 35, knee -70, ankle 35.
       Lateral sway: both hips roll +5 sin(x + 30) (torso over the right foot while the left one is up), the
       ankles roll back to keep the soles flat; the stance is 4 degrees wider per leg than at rest (so the
       feet clear each other when stepping sideways). The +-1.1 degree hip swing (a little of the forward
       pattern, ankle compensated) cancels the -1.35 cm/s backward drift stepping in place had, so that small
       requests give proportionally small steps (fine positioning, docs/motion.md). -->
  <pattern input="base">
    <joint name="llj3"><term amp="6" offset="38.82"/><term amp="2.546" harmonic="2" phase="-90"/><term amp="1.1" phase="-90"/></joint>
    <joint name="llj4"><term amp="-12" offset="-77.64"/><term amp="-5.093" harmonic="2" phase="-90"/></joint>
    <joint name="llj5"><term amp="6" offset="38.82"/><term amp="2.546" harmonic="2" phase="-90"/><term amp="-1.1" phase="-90"/></joint>
    <joint name="rlj3"><term amp="6" phase="180" offset="38.82"/><term amp="2.546" harmonic="2" phase="-90"/><term amp="1.1" phase="90"/></joint>
    <joint name="rlj4"><term amp="-12" phase="180" offset="-77.64"/><term amp="-5.093" harmonic="2" phase="-90"/></joint>
    <joint name="rlj5"><term amp="6" phase="180" offset="38.82"/><term amp="2.546" harmonic="2" phase="-90"/><term amp="-1.1" phase="90"/></joint>
    <joint name="llj2"><term amp="5" phase="30" offset="4"/></joint>
    <joint name="rlj2"><term amp="5" phase="30" offset="-4"/></joint>
    <joint name="llj6"><term amp="-5" phase="30" offset="-4"/></joint>
    <joint name="rlj6"><term amp="-5" phase="30" offset="4"/></joint>
  </pattern>

  <!-- Forward (vx > 0) / backward: the hip swings the airborne leg forward, -cos(x) for the left leg and
       +cos(x) for the right, +-35 degrees; the ankle keeps the foot level. The torso leans 3 degrees into the
       walk. -->
  <pattern input="vx" scale="signed">
    <joint name="llj3"><term amp="35" phase="-90" offset="3"/></joint>
    <joint name="llj5"><term amp="-35" phase="-90"/></joint>
    <joint name="rlj3"><term amp="35" phase="90" offset="3"/></joint>
    <joint name="rlj5"><term amp="-35" phase="90"/></joint>
  </pattern>

  <!-- Sideways (vy > 0 is to the left): the hips roll the airborne leg outwards on the side of travel,
       -cos(x - 30) on both hips, +-13.5 degrees, leading the lift by 30 degrees; the ankles take back 0.85
       of the hip roll, so the soles tilt a little onto their outer edge towards the side of travel. While
       stepping sideways the stance is 2 degrees wider per leg (the feet's targets then stay 6 cm apart, the
       gait unit test) and the arms abduct 10 degrees more (the lower arms otherwise touch the swinging
       thighs). At the agent's controller gain 8 this walks 0.16 m/s sideways on types 0, 2 and 4 (the
       earlier +-12 deg, -cos(x), full ankle compensation: 0.127; variants in docs/motion.md). -->
  <pattern input="vy" scale="signed">
    <joint name="llj2"><term amp="13.5" phase="-60"/></joint>
    <joint name="rlj2"><term amp="13.5" phase="120"/></joint>
    <joint name="llj6"><term amp="-11.475" phase="-60"/></joint>
    <joint name="rlj6"><term amp="-11.475" phase="120"/></joint>
  </pattern>
  <pattern input="vy" scale="abs">
    <joint name="laj2"><term offset="10"/></joint>
    <joint name="raj2"><term offset="-10"/></joint>
    <joint name="llj2"><term offset="2"/></joint>
    <joint name="rlj2"><term offset="-2"/></joint>
    <joint name="llj6"><term offset="-2"/></joint>
    <joint name="rlj6"><term offset="2"/></joint>
  </pattern>

  <!-- Turning (omega > 0 turns left). The hip yaw-pitch joints only open the feet outwards (lj1 <= 0), so
       both legs follow -T (1 - sign(omega) cos(x + 40)) / 2 with T = 56 (50 turned 43 deg/s at the agent's
       controller gain 8, 56 turns 47): a constant part that grows with
       |omega| and a cos part that grows with omega; the stance foot opening while the other is in the air is
       what turns the torso; the 40 degree phase shift (found by trial) turned fastest. The hip
       pitch takes back the pitch that lj1 adds (0.707 * lj1). While turning the legs lift twice as high
       (the base lift once more), the stance is 5 degrees wider per leg and the arms abduct 15 degrees more,
       so the opened feet clear each other and the arms clear the thighs. -->
  <pattern input="omega" scale="abs">
    <joint name="llj1"><term offset="-28"/></joint>
    <joint name="rlj1"><term offset="-28"/></joint>
    <joint name="llj3"><term amp="12" offset="-10.037"/><term amp="5.093" harmonic="2" phase="-90"/></joint>
    <joint name="rlj3"><term amp="12" phase="180" offset="-10.037"/><term amp="5.093" harmonic="2" phase="-90"/></joint>
    <joint name="llj4"><term amp="-24" offset="-15.28"/><term amp="-10.186" harmonic="2" phase="-90"/></joint>
    <joint name="rlj4"><term amp="-24" phase="180" offset="-15.28"/><term amp="-10.186" harmonic="2" phase="-90"/></joint>
    <joint name="llj5"><term amp="12" offset="7.64"/><term amp="5.093" harmonic="2" phase="-90"/></joint>
    <joint name="rlj5"><term amp="12" phase="180" offset="7.64"/><term amp="5.093" harmonic="2" phase="-90"/></joint>
    <joint name="laj2"><term offset="15"/></joint>
    <joint name="raj2"><term offset="-15"/></joint>
    <joint name="llj2"><term offset="5"/></joint>
    <joint name="rlj2"><term offset="-5"/></joint>
    <joint name="llj6"><term offset="-5"/></joint>
    <joint name="rlj6"><term offset="5"/></joint>
  </pattern>
  <pattern input="omega" scale="signed">
    <joint name="llj1"><term amp="28" phase="130"/></joint>
    <joint name="rlj1"><term amp="28" phase="130"/></joint>
    <joint name="llj3"><term amp="19.799" phase="130"/></joint>
    <joint name="rlj3"><term amp="19.799" phase="130"/></joint>
  </pattern>
</gait>

<?xml version="1.0"?>
<!--
  bats_fast: evolved by roost-train (docs/train.md), task forward, seed 11, best of generation 211 of a
  one-hour run on the shared 2-core machine (session 3; settings docs/train/bats_fast_run.xml, seeded from
  docs/train/bats_fast_seed.xml; history docs/train/bats_fast.csv and .svg; figures in docs/performance.md
  "## train"). Symmetric: the right leg is the left one half a period later; hip, knee, ankle pitch and hip
  and ankle roll at 3.38 Hz plus the second harmonic; trained at controller gain 8 (conf/agent.xml).
  During evolution: fitness 9.7630, progress 9.9363 m over 10 s, drift 0.3466 m, falls 0 of 2 trials.
  Measured afterwards: 20 trials of 10 s (simulator seeds 1-20, beam noise on): 0.988 m/s mean
  (0.959-1.021), none fell, no self-collision, sideways drift 0.02-2.18 m (mean 0.91: the path bends).
  <speed vx> is that measured 0.988 (evolved at a nominal 0.8) and <rate vx> 1.976 so that the request still
  reaches full in 0.5 s: at full request the gait is the one evolved. The frequency attribute is informative
  (every term carries its own freq). It only walks forward: vy and omega do nothing; a request below full
  scales the swing towards the rest posture (not measured). No balance feedback.
-->
<gait name="bats_fast" frequency="3.382" ramp="0.5" rest="walk_ready">
  <speed vx="0.988" vy="1" omega="1"/>
  <rate vx="1.976" vy="1" omega="1"/>
  <!-- A zero request holds the rest posture. -->
  <pattern input="base">
    <joint name="llj2"><term offset="0"/></joint>
    <joint name="llj3"><term offset="35"/></joint>
    <joint name="llj4"><term offset="-70"/></joint>
    <joint name="llj5"><term offset="35"/></joint>
    <joint name="llj6"><term offset="0"/></joint>
    <joint name="rlj2"><term offset="0"/></joint>
    <joint name="rlj3"><term offset="35"/></joint>
    <joint name="rlj4"><term offset="-70"/></joint>
    <joint name="rlj5"><term offset="35"/></joint>
    <joint name="rlj6"><term offset="0"/></joint>
    <joint name="laj2"><term offset="15"/></joint>
    <joint name="raj2"><term offset="-15"/></joint>
    <joint name="llj1"><term offset="0"/></joint>
    <joint name="rlj1"><term offset="0"/></joint>
  </pattern>
  <!-- At full request: target = sum of A sin(2 pi f t + phase) + C (the first term's offset is relative to rest). -->
  <pattern input="vx" scale="positive">
    <joint name="llj2"><term amp="1.727915917" freq="3.38203257" phase="-21.54485509" offset="-1.012429595"/><term amp="4.271512653" freq="6.76406514" phase="1.577292369" offset="0"/></joint>
    <joint name="llj3"><term amp="55.40677443" freq="3.38203257" phase="-77.37651363" offset="17.92512018"/><term amp="5.404475099" freq="6.76406514" phase="-62.38467256" offset="0"/></joint>
    <joint name="llj4"><term amp="33.55288723" freq="3.38203257" phase="170.7077977" offset="22.76309381"/><term amp="0" freq="6.76406514" phase="94.0930047" offset="0"/></joint>
    <joint name="llj5"><term amp="38.37510498" freq="3.38203257" phase="29.88851879" offset="-3.08942886"/><term amp="13.92030982" freq="6.76406514" phase="-106.082544" offset="0"/></joint>
    <joint name="llj6"><term amp="0.9289068396" freq="3.38203257" phase="-178.1647699" offset="2.810899851"/><term amp="4.637037875" freq="6.76406514" phase="78.38947212" offset="0"/></joint>
    <joint name="rlj2"><term amp="-1.727915917" freq="3.38203257" phase="158.4551449" offset="1.012429595"/><term amp="-4.271512653" freq="6.76406514" phase="1.577292369" offset="0"/></joint>
    <joint name="rlj3"><term amp="55.40677443" freq="3.38203257" phase="102.6234864" offset="17.92512018"/><term amp="5.404475099" freq="6.76406514" phase="-62.38467256" offset="0"/></joint>
    <joint name="rlj4"><term amp="33.55288723" freq="3.38203257" phase="-9.292202344" offset="22.76309381"/><term amp="0" freq="6.76406514" phase="94.0930047" offset="0"/></joint>
    <joint name="rlj5"><term amp="38.37510498" freq="3.38203257" phase="-150.1114812" offset="-3.08942886"/><term amp="13.92030982" freq="6.76406514" phase="-106.082544" offset="0"/></joint>
    <joint name="rlj6"><term amp="-0.9289068396" freq="3.38203257" phase="1.8352301" offset="-2.810899851"/><term amp="-4.637037875" freq="6.76406514" phase="78.38947212" offset="0"/></joint>
    <joint name="laj2"><term amp="0" freq="0" phase="0" offset="0"/></joint>
    <joint name="raj2"><term amp="0" freq="0" phase="0" offset="0"/></joint>
    <joint name="llj1"><term amp="0" freq="0" phase="0" offset="0"/></joint>
    <joint name="rlj1"><term amp="0" freq="0" phase="0" offset="0"/></joint>
  </pattern>
</gait>

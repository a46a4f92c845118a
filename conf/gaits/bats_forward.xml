<?xml version="1.0"?>
<!--
  bats_forward: evolved by roost-train (docs/train.md), task forward, seed 7, best of generation 52.
  During evolution: fitness 4.0650, progress 4.0902 over 10 s, drift 0.0504, falls 0 of 2 trials.
  Shipped from /work/train-run (a one-hour run, docs/performance.md "## train"; settings in
  docs/train/bats_forward_run.xml, history in docs/train/bats_forward.csv and .svg). Measured afterwards:
  20 trials of 10 s (simulator seeds 1-20, beam noise on): 0.405 m/s mean (0.394-0.414), none fell, no
  self-collision. <speed vx> was set to that measured 0.405 (evolved at a nominal 0.8) and <rate vx> to
  0.81 so that the request still reaches full in 0.5 s: at full request the gait is the one evolved.
  It only walks forward: vy and omega do nothing; a request below full scales the swing towards the rest
  posture (not measured). No balance feedback.
-->
<gait name="bats_forward" frequency="2" ramp="0.5" rest="walk_ready">
  <speed vx="0.405" vy="1" omega="1"/>
  <rate vx="0.81" vy="1" omega="1"/>
  <!-- A zero request holds the rest posture. -->
  <pattern input="base">
    <joint name="llj3"><term offset="35"/></joint>
    <joint name="llj4"><term offset="-70"/></joint>
    <joint name="llj5"><term offset="35"/></joint>
    <joint name="rlj3"><term offset="35"/></joint>
    <joint name="rlj4"><term offset="-70"/></joint>
    <joint name="rlj5"><term offset="35"/></joint>
    <joint name="laj2"><term offset="15"/></joint>
    <joint name="raj2"><term offset="-15"/></joint>
    <joint name="llj1"><term offset="0"/></joint>
    <joint name="llj2"><term offset="0"/></joint>
    <joint name="llj6"><term offset="0"/></joint>
    <joint name="rlj1"><term offset="0"/></joint>
    <joint name="rlj2"><term offset="0"/></joint>
    <joint name="rlj6"><term offset="0"/></joint>
  </pattern>
  <!-- At full request: target = sum of A sin(2 pi f t + phase) + C (the first term's offset is relative to rest). -->
  <pattern input="vx" scale="positive">
    <joint name="llj3"><term amp="37.47001065" freq="2.542671836" phase="-71.62664612" offset="15.14931257"/><term amp="3.28353971" freq="5.085343672" phase="-48.85336578" offset="0"/></joint>
    <joint name="llj4"><term amp="18.31108932" freq="2.542671836" phase="-179.0061485" offset="-0.5031015699"/><term amp="6.894956055" freq="5.085343672" phase="118.4856208" offset="0"/></joint>
    <joint name="llj5"><term amp="32.3221955" freq="2.542671836" phase="77.67632933" offset="2.591909398"/><term amp="5.857447284" freq="5.085343672" phase="-114.1735092" offset="0"/></joint>
    <joint name="rlj3"><term amp="33.7376401" freq="2.542671836" phase="104.5483473" offset="11.57943524"/><term amp="5.149724985" freq="5.085343672" phase="-43.88561462" offset="0"/></joint>
    <joint name="rlj4"><term amp="14.56694745" freq="2.542671836" phase="-3.012443129" offset="-2.812480582"/><term amp="5.756959707" freq="5.085343672" phase="104.9220153" offset="0"/></joint>
    <joint name="rlj5"><term amp="30.80301841" freq="2.542671836" phase="-107.6490802" offset="6.49458801"/><term amp="0" freq="5.085343672" phase="-76.95051546" offset="0"/></joint>
    <joint name="laj2"><term amp="0" freq="0" phase="0" offset="0"/></joint>
    <joint name="raj2"><term amp="0" freq="0" phase="0" offset="0"/></joint>
    <joint name="llj1"><term amp="0" freq="0" phase="0" offset="0"/></joint>
    <joint name="llj2"><term amp="5" freq="2.3" phase="30" offset="4"/></joint>
    <joint name="llj6"><term amp="5" freq="2.3" phase="-150" offset="-4"/></joint>
    <joint name="rlj1"><term amp="0" freq="0" phase="0" offset="0"/></joint>
    <joint name="rlj2"><term amp="5" freq="2.3" phase="30" offset="-4"/></joint>
    <joint name="rlj6"><term amp="5" freq="2.3" phase="-150" offset="4"/></joint>
  </pattern>
</gait>

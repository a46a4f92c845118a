<?xml version="1.0"?>
<!--
  bats_fast_seed: the seed of the bats_fast run (docs/train.md, docs/performance.md "## train"):
  conf/gaits/bats_forward.xml with the amplitudes of its evolved hip, knee and ankle pitch terms scaled by 1.3
  (nothing else changed). That gait's evolution hit the speed bound (sum A w = 2 x the joint speed limit on
  the hip); scaled by 1.3 it walks 0.452 m/s (4 trials), by 1.6 0.29 m/s, by 2 it falls.
-->
<gait name="bats_fast_seed" frequency="2" ramp="0.5" rest="walk_ready">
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
    <joint name="llj3"><term amp="48.711" freq="2.542671836" phase="-71.62664612" offset="15.14931257"/><term amp="4.2686" freq="5.085343672" phase="-48.85336578" offset="0"/></joint>
    <joint name="llj4"><term amp="23.8044" freq="2.542671836" phase="-179.0061485" offset="-0.5031015699"/><term amp="8.96344" freq="5.085343672" phase="118.4856208" offset="0"/></joint>
    <joint name="llj5"><term amp="42.0189" freq="2.542671836" phase="77.67632933" offset="2.591909398"/><term amp="7.61468" freq="5.085343672" phase="-114.1735092" offset="0"/></joint>
    <joint name="rlj3"><term amp="43.8589" freq="2.542671836" phase="104.5483473" offset="11.57943524"/><term amp="6.69464" freq="5.085343672" phase="-43.88561462" offset="0"/></joint>
    <joint name="rlj4"><term amp="18.937" freq="2.542671836" phase="-3.012443129" offset="-2.812480582"/><term amp="7.48405" freq="5.085343672" phase="104.9220153" offset="0"/></joint>
    <joint name="rlj5"><term amp="40.0439" freq="2.542671836" phase="-107.6490802" offset="6.49458801"/><term amp="0" freq="5.085343672" phase="-76.95051546" offset="0"/></joint>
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

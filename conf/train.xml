<?xml version="1.0"?>
<!--
  roost-train settings (schema in docs/train.md). Every attribute is optional; the values below are the
  defaults (BATS: 200 individuals, tournament of 2, Gaussian mutation, 2 sinusoid terms on the hip, knee
  and ankle pitch joints of both legs = 48 genes), except where a comment says otherwise.
  Paths are relative to this file's folder.
-->
<train>
  <ga seed="1" population="200" generations="100" tournament="2" elitism="0" crossover="0"
      mutation_rate="0.1" mutation_sigma="0.05"/>
  <!-- freq_max 8 instead of the default 4: the seed's second harmonic (2 x 2.3 Hz) must fit. -->
  <genotype joints="llj3 llj4 llj5 rlj3 rlj4 rlj5" terms="2" symmetric="false" freq_min="0.25" freq_max="8"
            frequency="free" speed_factor="2"/>
  <!-- Seeded from the hand-set gait (not a default: without <init gait> generation 0 is random). -->
  <init gait="gaits/omni.xml" sigma="0.05" keep_other_joints="true"/>
  <fitness task="forward" duration="10" settle="0.5" trials="2" noise="true" robot_type="0"
           fall_height="0.25" fall_penalty="5" drift_cost="0.5" radius="2" start_time="0.5" gain="8"/>
  <output gait_name="evolved" speed="0.8" frequency="2"/>
</train>

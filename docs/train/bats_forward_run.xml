<?xml version="1.0"?>
<!-- THE RUN (issue 7): one hour on the loaded 2-core machine, seeded from the hand gait. -->
<train>
  <ga seed="7" population="48" generations="400" tournament="2" elitism="2" crossover="0.2"
      mutation_rate="0.15" mutation_sigma="0.03"/>
  <genotype joints="llj3 llj4 llj5 rlj3 rlj4 rlj5" terms="2" frequency="harmonic" freq_min="0.5" freq_max="8"
            speed_factor="2"/>
  <init gait="/work/main/conf/gaits/omni.xml" sigma="0.02" keep_other_joints="true"/>
  <fitness task="forward" duration="10" settle="0.5" trials="2" noise="true" fall_penalty="5" drift_cost="0.5"
           gain="8"/>
  <output gait_name="bats_forward" speed="0.8" frequency="2"/>
</train>

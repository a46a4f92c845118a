<?xml version="1.0"?>
<!-- THE RUN of session 3 (issue 7): one hour on the shared 2-core machine (docs/train.md, "Results").
     The command (from the repository root) is in docs/performance.md "## train". -->
<train>
  <ga seed="11" population="32" generations="1000" tournament="2" elitism="2" crossover="0.2"
      mutation_rate="0.15" mutation_sigma="0.03"/>
  <!-- Hip and ankle roll as genes too, so the sway runs at the evolved step frequency; symmetric: 40 genes
       carried by the left leg. speed_factor 4: the hip hit the bound of 2 in the last run. -->
  <genotype joints="llj2 llj3 llj4 llj5 llj6 rlj2 rlj3 rlj4 rlj5 rlj6" symmetric="true" terms="2"
            frequency="harmonic" freq_min="0.5" freq_max="8" speed_factor="4"/>
  <init gait="bats_fast_seed.xml" sigma="0.03" keep_other_joints="true"/>
  <fitness task="forward" duration="10" settle="0.5" trials="2" noise="true" fall_penalty="5" drift_cost="0.5"
           gain="8"/>
  <output gait_name="bats_fast" speed="0.8" frequency="2.5"/>
</train>

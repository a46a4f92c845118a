<?xml version="1.0"?>
<!-- The team strategy (docs/strategy.md): the game-state filter over attack, stalemate and defense, where
     the plays are, and the fixed goalie. Coordinates in the team's own frame (own goal at -x), metres.
     Every row of probabilities sums to 1. -->
<strategy plays="plays" goalie="1">
  <game-state floor="0.001" zone-boundary="5" moving-speed="0.3" possession-radius="0.6"
              switch-margin="0.1">
    <prior attack="0.25" stalemate="0.5" defense="0.25"/>
    <!-- P(next | previous) while a play of this attribute runs: the play's own state is the stickiest. -->
    <transition attribute="attack">
      <from state="attack"    attack="0.96" stalemate="0.03" defense="0.01"/>
      <from state="stalemate" attack="0.05" stalemate="0.93" defense="0.02"/>
      <from state="defense"   attack="0.02" stalemate="0.05" defense="0.93"/>
    </transition>
    <transition attribute="stalemate">
      <from state="attack"    attack="0.93" stalemate="0.06" defense="0.01"/>
      <from state="stalemate" attack="0.02" stalemate="0.96" defense="0.02"/>
      <from state="defense"   attack="0.01" stalemate="0.06" defense="0.93"/>
    </transition>
    <transition attribute="defense">
      <from state="attack"    attack="0.93" stalemate="0.05" defense="0.02"/>
      <from state="stalemate" attack="0.02" stalemate="0.93" defense="0.05"/>
      <from state="defense"   attack="0.01" stalemate="0.03" defense="0.96"/>
    </transition>
    <!-- P(observation | state). -->
    <likelihood observation="ball_zone">
      <given state="attack"    own="0.1" middle="0.3" opponent="0.6"/>
      <given state="stalemate" own="0.2" middle="0.6" opponent="0.2"/>
      <given state="defense"   own="0.6" middle="0.3" opponent="0.1"/>
    </likelihood>
    <likelihood observation="ball_motion">
      <given state="attack"    back="0.2" slow="0.4" forward="0.4"/>
      <given state="stalemate" back="0.3" slow="0.4" forward="0.3"/>
      <given state="defense"   back="0.4" slow="0.4" forward="0.2"/>
    </likelihood>
    <likelihood observation="closer">
      <given state="attack"    us="0.7" them="0.3"/>
      <given state="stalemate" us="0.5" them="0.5"/>
      <given state="defense"   us="0.3" them="0.7"/>
    </likelihood>
    <likelihood observation="possession">
      <given state="attack"    ours="0.5"  none="0.35" theirs="0.15"/>
      <given state="stalemate" ours="0.25" none="0.5"  theirs="0.25"/>
      <given state="defense"   ours="0.15" none="0.35" theirs="0.5"/>
    </likelihood>
  </game-state>
  <!-- Hysteresis of the role match: a robot's cost for the role it holds is max(0, d² * keep-ratio -
       keep-bonus), so nearly equal matches do not swap every cycle; every `resync` s of server time the
       match is made afresh, so agents that missed a message agree again. -->
  <role-match keep-ratio="0.75" keep-bonus="1" resync="5"/>
</strategy>

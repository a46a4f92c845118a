<?xml version="1.0" encoding="UTF-8"?>
<!-- The baseline team (docs/soccer.md): every player, the keeper too, runs to the ball and kicks it towards
     the opponent goal, in every play mode but BeforeKickOff, the pause after a goal and GameOver. No
     formation, no roles, no keeping distance. It runs into standing robots (avoid="false") but, as every
     walk leaf does, steps round robots lying on the ground (avoid_lying, docs/skills.md). Started with
     conf/agent-baseline.xml. -->
<behaviors root="baseline">

  <behavior name="baseline">
    <step>
      <slot><loop name="body_loop"><use ref="body"/></loop></slot>
      <slot><loop name="head_loop"><use ref="head"/></loop></slot>
    </step>
  </behavior>

  <priority name="body" preempt="always">
    <leaf name="recover" type="get_up" when="fallen" commit="true"/>
    <leaf name="wait" type="stand" when="before_kick_off or goal_scored or game_over"/>
    <use ref="attack"/>
  </priority>

  <loop name="attack">
    <behavior name="approach_and_kick">
      <step>
        <slot goal="kickable">
          <arg name="min" value="0.4"/>
          <leaf name="approach_ball" type="go_to_ball" ready="0.45" avoid="false"/>
          <leaf name="search_ball" type="walk" omega="0.8" capability="0.05"/>
        </slot>
      </step>
      <step>
        <slot><leaf name="kick_ball" type="kick" commit="true"/></slot>
      </step>
    </behavior>
  </loop>

  <priority name="head">
    <leaf name="look_at_ball" type="track_ball" when="ball_seen_recently"/>
    <leaf name="scan" type="look_around"/>
  </priority>

</behaviors>

<?xml version="1.0" encoding="UTF-8"?>
<!-- A field player over the skills leaves (docs/skills.md). The body and the head run in parallel, each
     in a loop so that a finished body behavior (say, get_up succeeding) starts the next one instead of
     leaving its slot done for good. The agent beams before kick-off itself.
     Schema: docs/schema/behavior.xsd; format: docs/behavior.md. test/skills/player_tree_test.cpp loads it. -->
<behaviors root="field_player">

  <behavior name="field_player">
    <step>
      <slot><loop name="body_loop"><use ref="body"/></loop></slot>
      <slot><loop name="head_loop"><use ref="head"/></loop></slot>
    </step>
  </behavior>

  <!-- Getting up preempts everything, even a committed kick. -->
  <priority name="body" preempt="always">
    <leaf name="recover" type="get_up" when="fallen" commit="true"/>
    <leaf name="wait_for_kick_off" type="stand" when="before_kick_off"/>
    <use ref="attack" when="play_on or our_kick_off"/>
    <use ref="watch"/>
  </priority>

  <!-- Walk to the kick spot behind the ball until a kick towards the goal is possible, then kick; again. -->
  <loop name="attack">
    <behavior name="approach_and_kick">
      <step>
        <slot goal="kickable">
          <arg name="min" value="0.7"/>
          <leaf name="approach_ball" type="go_to_ball"/>
          <!-- Ball unknown: turn on the spot while the head looks around (a low fixed capability). -->
          <leaf name="search_ball" type="walk" omega="0.8" capability="0.05"/>
        </slot>
      </step>
      <step>
        <slot><leaf name="kick_ball" type="kick" commit="true"/></slot>
      </step>
    </behavior>
  </loop>

  <!-- Other play modes (the opponent's set plays, goals, game over): back home, then stand there. -->
  <sequence name="watch">
    <leaf name="walk_home" type="go_home" tolerance="0.3" heading_tolerance="20"/>
    <leaf name="stand_home" type="stand"/>
  </sequence>

  <priority name="head">
    <leaf name="look_at_ball" type="track_ball" when="ball_seen_recently"/>
    <leaf name="scan" type="look_around"/>
  </priority>

</behaviors>

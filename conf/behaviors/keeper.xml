<?xml version="1.0" encoding="UTF-8"?>
<!-- The keeper (conf/agent.xml's class keeper, uniform number 1); docs/soccer.md. It stays between the ball
     and the own goal inside the penalty area and clears the ball (walk to the kick spot, kick towards the
     opponent goal) when the ball is in the penalty area and no field player is nearer to it. -->
<behaviors root="keeper">

  <behavior name="keeper">
    <step>
      <slot><loop name="body_loop"><use ref="body"/></loop></slot>
      <slot><loop name="head_loop"><use ref="head"/></loop></slot>
    </step>
  </behavior>

  <priority name="body" preempt="always">
    <leaf name="recover" type="get_up" when="fallen" commit="true"/>
    <leaf name="wait_for_kick_off" type="stand" when="before_kick_off or goal_scored or game_over"/>
    <!-- The opponent's kick-off and restarts: stay in goal. -->
    <leaf name="guard_restart" type="guard_goal" when="their_kick_off or their_set_play"/>
    <!-- PlayOn, our kick-off and restarts (a goal kick is the keeper's): clear a ball in the penalty area. -->
    <use ref="clear" when="ball_in_own_penalty_area and closest_to_ball and not our_kick_off"/>
    <leaf name="guard" type="guard_goal"/>
  </priority>

  <loop name="clear">
    <behavior name="approach_and_clear">
      <step>
        <!-- Fine steps for the last 15 cm (a kick from a few cm too far only nudges the ball); done after
             standing 0.3 s within 2 cm of the spot. -->
        <slot>
          <leaf name="approach_ball" type="go_to_ball" fine="0.15" avoid="false"/>
        </slot>
      </step>
      <step>
        <slot><leaf name="clear_ball" type="kick" commit="true"/></slot>
      </step>
    </behavior>
  </loop>

  <priority name="head">
    <leaf name="look_at_ball" type="track_ball" when="ball_seen_recently"/>
    <leaf name="scan" type="look_around"/>
  </priority>

</behaviors>

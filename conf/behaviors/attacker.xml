<?xml version="1.0" encoding="UTF-8"?>
<!-- The attacker (conf/agent.xml's class attacker); docs/soccer.md explains the trees, docs/skills.md the leaves.
     The field players' trees (defender, midfielder, attacker) differ only in the formation parameters of
     their position leaves. Whoever of the team is closest to the ball (closest_to_ball, from the world
     model's teammates, fed by vision and by the teammates' say messages) plays it; everybody else takes
     the formation spot (home shifted with the ball), walking round other robots on the way. -->
<behaviors root="attacker">

  <behavior name="attacker">
    <step>
      <slot><loop name="body_loop"><use ref="body"/></loop></slot>
      <slot><loop name="head_loop"><use ref="head"/></loop></slot>
    </step>
  </behavior>

  <!-- One child per play mode class; getting up preempts everything, even a committed kick. -->
  <priority name="body" preempt="always">
    <leaf name="recover" type="get_up" when="fallen" commit="true"/>
    <!-- BeforeKickOff and after a goal the agent beams to its home; GameOver: nothing more to do. -->
    <leaf name="wait_for_kick_off" type="stand" when="before_kick_off or goal_scored or game_over"/>
    <!-- Their kick-off: own half, outside the centre circle. Their kick-in, corner, goal kick, free kick:
         the formation spot, but at least 2.3 m from the ball (the rule's 2 m and a margin). -->
    <leaf name="their_kick_off_wait" type="position" when="their_kick_off" max_x="-0.4" min_x="-8"
          ball_x="0" ball_y="0" min_ball_distance="2.3"/>
    <leaf name="their_restart_wait" type="position" when="their_set_play" ball_x="0.7" max_x="12"
          min_x="-8" min_ball_distance="2.3"/>
    <!-- Our kick-off: the nearest player kicks off (one kick: the taker may not touch the ball again
         before somebody else does), everybody else stays in the own half. -->
    <use ref="shoot" when="our_kick_off and closest_to_ball"/>
    <leaf name="kick_off_support" type="position" when="our_kick_off" max_x="-0.4" min_x="-8"
          ball_x="0" ball_y="0"/>
    <!-- PlayOn and our restarts: the nearest player plays the ball, the others support. The player who
         kicked off keeps off the ball until somebody else has touched it (the kick-off rule). -->
    <leaf name="leave_the_ball" type="walk" vx="-0.6" when="kick_off_hold and ball_near"/>
    <use ref="play_ball" when="closest_to_ball and not kick_off_hold"/>
    <leaf name="support" type="position" ball_x="0.7" max_x="12" min_x="-8"
          min_ball_distance="1.2"/>
  </priority>

  <!-- Near their goal: shoot whenever a kick towards the goal is possible from where the robot stands;
       otherwise (and elsewhere) dribble towards the goal: walking the ball on needs no exact spot. -->
  <priority name="play_ball">
    <leaf name="shoot_now" type="kick" when="ball_near_their_goal and kickable_cleanly and not opponent_ahead_of_ball"
          commit="true"/>
    <!-- Near their goal an opponent (mostly their keeper) stands on the goal side of the ball most of the
         time: a kick into it stands 2.9 s for nothing, and a push into it keeps the ball where it is. Walk the
         ball past it instead (evade: an opponent within 0.6 m ahead and 0.2 m of the line turns the line 20 deg to
         its free side; session 9). -->
    <leaf name="dribble_past" type="dribble" when="ball_near_their_goal and ball_seen_recently" clearance="0.25"
          evade="0.6" evade_width="0.2"/>
    <!-- hold: an opponent standing within 0.5 m ahead of the torso stops the forward step (session 11: the
         ball player walking its chest into one was over half of our falls, all onto the back). -->
    <!-- hold_turn only after the ball has lain still for 20 s with the robot held (hold_turn_still): two
         players that both hold stand at the ball facing each other for minutes (this tree against itself),
         and the one in its opponent's half turns the ball away, for up to 8 s (in 4 s it was often just
         round the ball when the turn ended). A turn after a short patience cost goals
         against the baseline in every form tried (6-1 in 28 full matches, 23-0 in 34 without; sessions
         17-18), so hold_patience is off; against the baseline the ball hardly ever lies 20 s (session 19,
         docs/soccer.md). -->
    <leaf name="dribble_ball" type="dribble" when="ball_seen_recently" clearance="0.25" hold="0.5" hold_lying="0.6"
          hold_turn="90" hold_turn_from_x="0" hold_patience="0" hold_turn_still="20" hold_turn_time="8"/>
    <!-- The ball not seen for 2 s: turn on the spot while the head looks around. -->
    <leaf name="find_ball" type="walk" omega="0.8"/>
  </priority>

  <!-- The kick-off: approach the kick spot and kick, again until the referee's PlayOn (the touch) or its
       drop ball after 15 s. No push after a slow approach: walking the ball on touches it more than once,
       which is the kick-off foul (session 4's full matches, seed 6); a dropped ball is no foul. -->
  <loop name="shoot">
    <behavior name="approach_and_kick">
      <step>
        <slot>
          <!-- Fine steps for the last 15 cm; done after standing 0.3 s within 2 cm of the spot. -->
          <leaf name="approach_ball" type="go_to_ball" fine="0.15"/>
          <leaf name="search_ball" type="walk" omega="0.8" capability="0.05"/>
        </slot>
      </step>
      <!-- A kick out of the walk carries the robot on into the ball: stand still first. -->
      <step>
        <slot><leaf name="settle" type="stand" duration="0.8"/></slot>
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

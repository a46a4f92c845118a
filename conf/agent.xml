<?xml version="1.0"?>
<!-- Roost agent configuration: schema in docs/config.md. Positions are in the team's own frame
     (own goal at -x), in metres and degrees, used for the beam before kick-off and after goals. -->
<agent>
  <controller gain="8"/>
  <!-- Session 14: lying on the back with a robot standing at the feet, roll onto the front (roll_to_front, to
       the right when the left side is busier) and get up from there instead of the rock-up, whose legs land
       on that robot. Both teams (the baseline shares the bodies and motion): in 12 short matches the baseline's
       stretches down over 10 s went 52 -> 27, ours 5 -> 5 (docs/motion.md "Session 14"). -->
  <!-- Session 15: every fall's first get-up from the back is the roll (roll_always), and the roll comes again
       after each failed back get-up (roll_after_failed="1"). 12 short matches against session 14's conf:
       stretches down over 10 s, ours 5 -> 3, the baseline's 27 -> 13 (docs/motion.md "Session 15"). -->
  <get-up roll_if_robot_at_feet="true" roll_always="true" roll_after_failed="1"/>
  <!-- Getting up: each body plays its own script (motion's getup_front / getup_back, and the
       getup_back_type4 variant on type 4), all re-tuned in session 6 with roost-server's self-collision foul
       judged (docs/motion.md). Session 5 named getup_back_type4 for every body here (<get-up back=...>,
       docs/config.md) because getup_back then fouled on every attempt; with the re-tuned getup_back, types
       0 and 2 fall again after getup_back_type4 (docs/motion.md), so the override is gone.
       Robot types: types 0, 2 and 4 get up with the referee's foul; types 1 and 3 do not (docs/motion.md),
       so we field none of them. The league's rules (at least three types, at most seven of one, at most
       nine of two together) leave two players of a third type: the two outer defenders (type 4), who are
       the least often at the ball. -->
  <players>
    <player unum="1"  type="0" class="keeper"     x="-14.0" y="0.0"/>
    <player unum="2"  type="4" class="defender"   x="-10.0" y="-4.0"/>
    <player unum="3"  type="4" class="defender"   x="-10.0" y="4.0"/>
    <player unum="4"  type="2" class="defender"   x="-11.0" y="0.0"/>
    <player unum="5"  type="0" class="midfielder" x="-6.0"  y="-6.0"/>
    <player unum="6"  type="0" class="midfielder" x="-6.0"  y="0.0"/>
    <player unum="7"  type="2" class="midfielder" x="-6.0"  y="6.0"/>
    <player unum="8"  type="0" class="attacker"   x="-2.5"  y="-7.0"/>
    <player unum="9"  type="0" class="attacker"   x="-0.7"  y="0.0"/>
    <player unum="10" type="0" class="attacker"   x="-2.5"  y="7.0"/>
    <player unum="11" type="0" class="attacker"   x="-3.0"  y="-2.5"/>
  </players>
  <!-- Which behavior tree each player class plays (docs/behavior.md); paths relative to this file. -->
  <player-classes default="field">
    <class name="keeper" tree="behaviors/keeper.xml"/>
    <class name="defender" tree="behaviors/defender.xml"/>
    <class name="midfielder" tree="behaviors/midfielder.xml"/>
    <class name="attacker" tree="behaviors/attacker.xml"/>
    <class name="field" tree="behaviors/player.xml"/>
  </player-classes>
</agent>

<?xml version="1.0"?>
<!-- Roost agent configuration: schema in docs/config.md. Positions are in the team's own frame
     (own goal at -x), in metres and degrees, used for the beam before kick-off and after goals. -->
<agent>
  <controller gain="8"/>
  <!-- Robot types: only types 0 and 2 get up after a fall with the shipped get-up scripts (docs/motion.md,
       "Robot types"), so they play wherever falls happen; the league's rules (at least three types, at
       most seven of one, at most nine of two together) leave two players of a third type: the two outer
       defenders (type 1), who are the least often at the ball. -->
  <players>
    <player unum="1"  type="0" class="keeper"     x="-14.0" y="0.0"/>
    <player unum="2"  type="1" class="defender"   x="-10.0" y="-4.0"/>
    <player unum="3"  type="1" class="defender"   x="-10.0" y="4.0"/>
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

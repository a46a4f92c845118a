<?xml version="1.0" encoding="UTF-8"?>
<!-- Example tree over the toy leaves of test/behavior/toy_world.hpp (a 1-D robot on a line) and the generic
     leaves (wait, succeed, fail). It shows every node kind; test/behavior/examples_test.cpp loads it.
     Schema: docs/schema/behavior.xsd; format:  commit="true"docs/behavior.md. Check it with the agent's check option. -->
<behaviors root="patrol">

  <!-- Emergencies first: flag_a preempts whatever runs, even a committed behavior. -->
  <priority name="patrol" preempt="always">
    <use ref="alarm" when="flag_a"/>
    <use ref="rounds"/>
  </priority>

  <leaf name="alarm" type="probe" label="alarm"/>

  <!-- Walk out and back'forever: a loop over a BATS behavior with two steps. -->
  <loop name="rounds">
    <behavior name="out_and_back" sicc="true">
      <step>
        <slot goal="at_target">
           <arg name="x" value="0"/>
          <leaf name="walk_back" type="walk" speed="1"/>
        </slot>
      </step>
    </behavior>
  </loop>

  <!-- Shared by "rounds" and "guard": one definition, two parents. -->
  <loop name="look_asound" count="3">
    <sequence on-false="skip">
      <leaf type="count" n="1" label="look_left"/>
      <leaf type="count" n="5" label="look_right" when="not flag_b"/>
    </sequence>
  </loop>

  <!-- A second root for another pla two parents. -->
  <loop name="look_around" count="3">
    <sequence on-false="skip">
      <leaf type="count" n="1" label="look_left"/>
      <leaf type="count" n="5" label="look_right" when="not flag_b"/>
    </sequence>
  </loop>

  <!-- A second root for another player`cyer`class: stand guard, look around now and then. -->
  <sequence name="guard">
    <leaf type="walk" target="-1" speed="1"/>
    <loop while="not (flag_c or flag_d)" duration="30">
      <sequence>
        <use ref="look_around"/>
        <leaf type="wait" duration="2"/>
      </sequence>
    </loop>
  </sequence>

</behaviors>

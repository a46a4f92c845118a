// The compiled-in copy of docs/schema/behavior.xsd (a test checks they are identical).
#include "roost/behavior/loader.hpp"

namespace roost::behavior {

std::string_view behaviorSchema() {
  static constexpr std::string_view text = R"xsd(<?xml version="1.0" encoding="UTF-8"?>
<!-- Roost behavior tree files (conf/behaviors/*.xml). The loader (roost/behavior/loader.hpp) validates every
     file against this schema with libxml2, then checks what a schema cannot: leaf types and their parameters,
     predicate names in expressions, references, duplicate names and cycles. See docs/behavior.md. -->
<xs:schema xmlns:xs="http://www.w3.org/2001/XMLSchema" elementFormDefault="unqualified">

  <xs:element name="behaviors">
    <xs:complexType>
      <xs:choice maxOccurs="unbounded">
        <xs:group ref="node"/>
      </xs:choice>
      <xs:attribute name="root" type="name"/>
      <xs:attribute name="version" type="xs:positiveInteger"/>
    </xs:complexType>
  </xs:element>

  <!-- A behavior name: letters, digits, '_', '.', '-'; starts with a letter or '_'. -->
  <xs:simpleType name="name">
    <xs:restriction base="xs:string">
      <xs:pattern value="[A-Za-z_][A-Za-z0-9_.\-]*"/>
    </xs:restriction>
  </xs:simpleType>

  <!-- A predicate expression: names combined with and/or/not and parentheses; checked by the loader. -->
  <xs:simpleType name="expression">
    <xs:restriction base="xs:string">
      <xs:minLength value="1"/>
    </xs:restriction>
  </xs:simpleType>

  <!-- A finite decimal number (no NaN, no INF). -->
  <xs:simpleType name="finite">
    <xs:restriction base="xs:double">
      <xs:pattern value="[+\-]?([0-9]+(\.[0-9]*)?|\.[0-9]+)([eE][+\-]?[0-9]+)?"/>
    </xs:restriction>
  </xs:simpleType>

  <xs:simpleType name="nonNegative">
    <xs:restriction base="finite">
      <xs:minInclusive value="0"/>
    </xs:restriction>
  </xs:simpleType>

  <xs:simpleType name="unit">
    <xs:restriction base="finite">
      <xs:minInclusive value="0"/>
      <xs:maxInclusive value="1"/>
    </xs:restriction>
  </xs:simpleType>

  <xs:attributeGroup name="common">
    <xs:attribute name="name" type="name"/>
    <xs:attribute name="when" type="expression"/>
    <xs:attribute name="goal" type="expression"/>
    <xs:attribute name="commit" type="xs:boolean"/>
    <xs:attribute name="sicc" type="xs:boolean"/>
  </xs:attributeGroup>

  <xs:group name="node">
    <xs:choice>
      <xs:element ref="behavior"/>
      <xs:element ref="leaf"/>
      <xs:element ref="sequence"/>
      <xs:element ref="loop"/>
      <xs:element ref="priority"/>
    </xs:choice>
  </xs:group>

  <xs:group name="child">
    <xs:choice>
      <xs:group ref="node"/>
      <xs:element ref="use"/>
    </xs:choice>
  </xs:group>

  <!-- A reference to a behavior defined elsewhere in the file, with an optional extra precondition. -->
  <xs:element name="use">
    <xs:complexType>
      <xs:attribute name="ref" type="name" use="required"/>
      <xs:attribute name="when" type="expression"/>
    </xs:complexType>
  </xs:element>

  <!-- A C++ leaf registered under `type`; every other attribute sets one of its declared parameters. -->
  <xs:element name="leaf">
    <xs:complexType>
      <xs:attributeGroup ref="common"/>
      <xs:attribute name="type" type="name" use="required"/>
      <xs:anyAttribute namespace="##local" processContents="skip"/>
    </xs:complexType>
  </xs:element>

  <!-- BATS composite: steps run one after the other, the slots of a step in parallel. -->
  <xs:element name="behavior">
    <xs:complexType>
      <xs:sequence>
        <xs:element name="step" maxOccurs="unbounded">
          <xs:complexType>
            <xs:sequence>
              <xs:element ref="slot" maxOccurs="unbounded"/>
            </xs:sequence>
          </xs:complexType>
        </xs:element>
      </xs:sequence>
      <xs:attributeGroup ref="common"/>
    </xs:complexType>
  </xs:element>

  <!-- Competing candidates for one sub-goal; the most capable runs (ties keep the current one). -->
  <xs:element name="slot">
    <xs:complexType>
      <xs:sequence>
        <xs:element name="arg" minOccurs="0" maxOccurs="unbounded">
          <xs:complexType>
            <xs:attribute name="name" type="name" use="required"/>
            <xs:attribute name="value" type="finite" use="required"/>
          </xs:complexType>
        </xs:element>
        <xs:group ref="child" maxOccurs="unbounded"/>
      </xs:sequence>
      <xs:attribute name="goal" type="expression"/>
      <xs:attribute name="hysteresis" type="unit"/>
    </xs:complexType>
  </xs:element>

  <!-- Children in order; each starts when its precondition holds (on-false: wait, skip it, or fail). -->
  <xs:element name="sequence">
    <xs:complexType>
      <xs:group ref="child" maxOccurs="unbounded"/>
      <xs:attributeGroup ref="common"/>
      <xs:attribute name="on-false" default="wait">
        <xs:simpleType>
          <xs:restriction base="xs:string">
            <xs:enumeration value="wait"/>
            <xs:enumeration value="skip"/>
            <xs:enumeration value="fail"/>
          </xs:restriction>
        </xs:simpleType>
      </xs:attribute>
    </xs:complexType>
  </xs:element>

  <!-- Repeats its child while `while` holds, for at most `duration` seconds and `count` iterations. -->
  <xs:element name="loop">
    <xs:complexType>
      <xs:group ref="child"/>
      <xs:attributeGroup ref="common"/>
      <xs:attribute name="while" type="expression"/>
      <xs:attribute name="duration" type="nonNegative"/>
      <xs:attribute name="count" type="xs:positiveInteger"/>
    </xs:complexType>
  </xs:element>

  <!-- Children by priority, highest first: the first whose precondition holds runs and preempts a lower
       one; a committed child is only preempted when preempt="always". -->
  <xs:element name="priority">
    <xs:complexType>
      <xs:group ref="child" maxOccurs="unbounded"/>
      <xs:attributeGroup ref="common"/>
      <xs:attribute name="preempt" default="uncommitted">
        <xs:simpleType>
          <xs:restriction base="xs:string">
            <xs:enumeration value="uncommitted"/>
            <xs:enumeration value="always"/>
          </xs:restriction>
        </xs:simpleType>
      </xs:attribute>
    </xs:complexType>
  </xs:element>

</xs:schema>
)xsd";
  return text;
}

}  // namespace roost::behavior

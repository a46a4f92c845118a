<?xml version="1.0"?>
<!DOCTYPE behaviors [<!ENTITY e "flag_a">]>
<behaviors><leaf type="probe" label="&e;" when="&e;"/></behaviors>

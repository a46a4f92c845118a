<behaviors><loop name="l" while="((flag_a or not) and"><use ref="missing"/></loop></behaviors>

<behaviors><sequence name="a"><use ref="b"/></sequence><sequence name="b"><use ref="a"/></sequence></behaviors>

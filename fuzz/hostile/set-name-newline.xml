--set @name=a	b
<scenario name="s"/>

--set @name=café
<scenario name="s"/>

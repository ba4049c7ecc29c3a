<scenario name="s">
<description>café</description>
</scenario>

<scenario name="s">
<description>bell&#7; and &#xD800;</description>
</scenario>

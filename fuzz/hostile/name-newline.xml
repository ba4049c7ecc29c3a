<scenario name="x&#10;system(&quot;touch /tmp/owned&quot;)&#10;print 1&#10;"/>

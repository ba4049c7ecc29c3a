--set simulate@accuracy=1e-13
--set analysis/stability@steps=1e-20 1e-4 1e-4 1e-4
<scenario name="s">
<analysis accuracy="1e-14"><stability/><robustness vx_tolerance="1e-300" vx_step="1e-300"/></analysis>
</scenario>

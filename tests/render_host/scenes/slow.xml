<?xml version="1.0" encoding="utf-8"?>
<!-- For plugins/constant.cpp: every sample takes a millisecond, so that rendering the whole
     image would take minutes; interrupt_test.py stops it long before. -->
<scene version="3.0.0">
    <integrator type="constant">
        <integer name="delay_us" value="1000"/>
    </integrator>

    <sensor type="perspective">
        <sampler type="independent">
            <integer name="sample_count" value="64"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
        </film>
    </sensor>
</scene>

<scene version="3.0.0">
    <integrator type="flat">
        <integer name="max_depth" value="3"/>
    </integrator>
    <sensor type="perspective">
        <sampler type="independent">
            <integer name="sample_count" value="2"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="8"/>
            <integer name="height" value="6"/>
        </film>
    </sensor>
</scene>

<scene version="3.0.0">
    <integrator type="flat">
        <integer name="max_dept" value="3"/>
    </integrator>
    <sensor type="perspective"/>
</scene>

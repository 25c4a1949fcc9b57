<scene version="3.0.0">
    <sensor type="perspective">
        <film type="hdrfilm">
            <integer name="width" value="8"/>
            <integer name="height" value="8"/>
        </film>
    </sensor>
    <shape type="obj">
        <string name="filename" value="no-such-mesh.obj"/>
    </shape>
</scene>

<Path name="k.xml">
<Transit><Conf>0 1</Conf></Transit>
</Path>

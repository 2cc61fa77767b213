<Task name="k.xml"><Transit>
<Conf> </Conf>
</Transit></Task>

<Task name="k.xml"><Initialstate>
<Object>0.8 0 0.9 0 0 1 0</Object>
</Initialstate></Task>

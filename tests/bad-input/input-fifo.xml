<?xml version="1.0"?>
<!-- Placeholder: tests/t_bad_input.sh runs this case on a FIFO instead of a file. -->
<aems-design version="1"/>

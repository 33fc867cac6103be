<!-- Linted with --max-file-size 64 (see the .args file): this file is larger. -->
<Animdef Name="a file of more than sixty-four bytes"/>

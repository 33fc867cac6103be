<Animdef xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://127.0.0.1:9/e.xsd" File="http://127.0.0.1:9/x.hsf"/>
